// GCC 12 reports the AVX-512 square root's undefined pass-through operand
// (_mm512_undefined_pd, inlined from <experimental/simd>) as uninitialised
// here; it is unused by construction (all lanes are computed).
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <ice_impact/material/elastic_constants.h>
#include <ice_impact/solver/hexahedron.h>
#include <ice_impact/solver/solid_shell_kernel.h>
#include <ice_impact/utilities/simd_lanes.h>

#include "solid_shell_batch_update.h"
#include "solid_shell_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    namespace
    {
      using dealii::SymmetricTensor;
      using namespace SolidShellFrame;

      /** Elements handled together: one virtual material call per batch. */
      constexpr unsigned int batch_size = 32;

      struct Scratch
      {
        bool   active;
        double mid_volume;
        double point_volume[max_thickness_points];
        double hourglass_increment[n_hourglass];
        double hourglass_stiffness[n_hourglass];
        double end_modes[8][3];
        double bulk_viscosity;
        double volumetric_increment;
      };


      /**
       * The kernel of compute_solid_shell_forces() for one range, in
       * batches of elements whose thickness points are contiguous: the
       * kinematics of each element in its corotational frame, one material
       * update for the batch's points (with the secant iterations that make
       * the thickness stress uniform), and each element's failure,
       * energies and nodal forces. The geometric stages (kinematics, stress
       * and hourglass resultants) run one element per lane of @p Number
       * (SimdLanes, or double: the scalar reference with the same
       * arithmetic); the material update and the thickness means run per
       * point and per element.
       */
      template <typename Number>
      class ShellKernel
      {
      public:
        using Lane                      = Lanes<Number>;
        static constexpr unsigned int W = Lane::size;
        static_assert(batch_size % W == 0, "a batch holds whole lane groups");

        ShellKernel(const Material::Interface &model,
                    const ElementSettings &    settings,
                    const SolidShellSettings & shell,
                    const double               dt,
                    const NodalView &          nodal,
                    ElementArrays &            elements)
          : model(model)
          , settings(settings)
          , shell(shell)
          , dt(dt)
          , nodal(nodal)
          , elements(elements)
          , elastic(elastic_constants(model))
          , M(elastic.p_wave_modulus)
          , lambda(elastic.lame_lambda)
          , G(elastic.shear_modulus)
          , E_plane(elastic.youngs_modulus / (1 - elastic.poissons_ratio * elastic.poissons_ratio))
          , finite(settings.finite_deformation)
          , batch(model, elements, shell)
        {
          SolidShell::gauss_rule(shell.thickness_points, zeta, weight);
        }

        KernelTotals
        run(const unsigned int begin, const unsigned int end)
        {
          for (unsigned int first = begin; first < end; first += batch_size)
            {
              const unsigned int n = std::min(batch_size, end - first);
              batch.save(first, n);
              P0 = batch.first_point();
              for (unsigned int b0 = 0; b0 < n; b0 += W)
                if (start_group(groups[b0 / W], first, b0, n))
                  kinematics(groups[b0 / W]);
              update_materials(first, n);
              for (unsigned int b0 = 0; b0 < n; b0 += W)
                {
                  Group &g = groups[b0 / W];
                  bool   forces = false;
                  for (unsigned int l = 0; l < W; ++l)
                    if (g.present[l] && scratch[g.b0 + l].active)
                      forces |= finish(g.element[l], scratch[g.b0 + l], ending[g.b0 + l]);
                    else if (g.present[l])
                      ending[g.b0 + l].forces = false;
                  if (forces)
                    forces_and_state(g);
                }
            }
          return totals;
        }

      private:
        /** The lanes of one group: batch slot b0 + l holds element element[l]. */
        struct Group
        {
          unsigned int b0;
          unsigned int element[W];
          unsigned int p0[W]; ///< first point, relative to the batch's
          bool         present[W];
        };

        /** What the last stage takes from an element's per-element part. */
        struct Ending
        {
          bool                  forces;
          double                Qh[n_hourglass];
          double                q_new;
          SymmetricTensor<2, 3> stress, plastic_strain;
          double                equivalent_plastic_strain;
        };

        static const Material::ElasticConstants &
        elastic_constants(const Material::Interface &model)
        {
          const Material::ElasticConstants *elastic = model.isotropic_elasticity();
          AssertThrow(elastic != nullptr, dealii::ExcMessage("the solid-shell element needs a material model with "
                                                             "isotropic elasticity"));
          return *elastic;
        }

        /**
         * Lanes b0, b0 + 1, ... of the batch at @p first: their elements
         * (a lane past the batch's end repeats its first element and is not
         * present), zero increments, activity.
         */
        bool
        start_group(Group &g, const unsigned int first, const unsigned int b0, const unsigned int n)
        {
          g.b0            = b0;
          bool any_active = false;
          for (unsigned int l = 0; l < W; ++l)
            {
              g.present[l] = b0 + l < n;
              g.element[l] = first + b0 + (g.present[l] ? l : 0);
              g.p0[l]      = elements.first_point[g.element[l]] - P0;
              if (!g.present[l])
                continue;
              Scratch &s = scratch[b0 + l];
              s.active   = !elements.states[g.element[l]].failed;
              any_active = any_active || s.active;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                increments[g.p0[l] + k] = SymmetricTensor<2, 3>();
            }
          return any_active;
        }

        /** Whether lane @p l computes: present, and its element active. */
        bool
        computes(const Group &g, const unsigned int l) const
        {
          return g.present[l] && scratch[g.b0 + l].active;
        }

        /** An element of the group turned inside out: it drops out, and the run reports the first one. */
        void
        drop_inverted(const Group &g, const unsigned int l)
        {
          if (totals.inverted_element < 0)
            totals.inverted_element = g.element[l];
          scratch[g.b0 + l].active = false;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            increments[g.p0[l] + k] = SymmetricTensor<2, 3>();
        }

        /** The lanes' values of @p value(l) as one Number. */
        template <typename Value>
        Number
        from_lanes(const Value &value) const
        {
          double lanes[W];
          for (unsigned int l = 0; l < W; ++l)
            lanes[l] = value(l);
          return Lane::load(lanes);
        }

        /** Stage 1: kinematics of the group's elements on the mid-step configuration, local frame. */
        void
        kinematics(Group &g)
        {
          unsigned int node[8][W];
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int l = 0; l < W; ++l)
              node[I][l] = elements.nodes[g.element[l]][I];
          Number X[8][3], du[8][3], x_mid[8][3];
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              {
                X[I][c]  = Lane::gather(nodal.reference_position + c, node[I]);
                du[I][c] = Lane::gather(nodal.velocity + c, node[I]);
                du[I][c] *= dt;
                x_mid[I][c] = finite ? X[I][c] + Lane::gather(nodal.displacement + c, node[I]) - 0.5 * du[I][c] : X[I][c];
              }
          Number a_mid[8][3], du_modes[8][3];
          Hexahedron::to_modes(x_mid, a_mid);
          Hexahedron::to_modes(du, du_modes);
          for (unsigned int p = 0; p < 8; ++p)
            for (unsigned int c = 0; c < 3; ++c)
              {
                const Number end = finite ? Number(a_mid[p][c] + 0.5 * du_modes[p][c]) : a_mid[p][c];
                for (unsigned int l = 0; l < W; ++l)
                  if (g.present[l])
                    scratch[g.b0 + l].end_modes[p][c] = Lane::get(end, l);
              }

          Number Q[3][3], a[8][3], v[8][3];
          local_frame(a_mid, Q);
          to_local(Q, a_mid, a);
          to_local(Q, du_modes, v);
          Number volume, volumetric_increment;
          point_strains(g, a, v, volume, volumetric_increment);
          hourglass_setup(g, a, v, volume);
          bulk_viscosity(g, volume, volumetric_increment, norm(a[4]));
        }

        /**
         * The strain increment at each thickness point (0, 0, ζ_k): L = [ũ1
         * + ζ ũ5, ũ2 + ζ ũ6, ũ4] J⁻¹, the ζ terms carry bending; then the
         * enhanced thickness strain Δε33 += d_k with Σ dV_k d_k = 0, chosen
         * so that the thickness stress is uniform through the thickness (its
         * mean is set by the element's thickness stretch): exact for an
         * elastic step, d_k = (σ̄33 - σ33_k)/M. An element that has turned
         * inside out drops out.
         */
        void
        point_strains(Group &g, const Number (&a)[8][3], const Number (&v)[8][3], Number &volume,
                      Number &volumetric_increment)
        {
          volume                 = 0.;
          volumetric_increment   = 0.;
          Number sigma33_sum     = 0.;
          auto   inverted        = Number(0.) > Number(0.);
          Number point_volume[max_thickness_points], de[max_thickness_points][6], saved33[max_thickness_points];
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              Number       Ji[3][3];
              const Number det = jacobian_inverse(a, zeta[k], Ji);
              inverted         = inverted || !(det > 0.);
              const Number dV  = 4 * weight[k] * det;
              point_volume[k]  = dV;
              volume += dV;
              Number L[3][3];
              for (unsigned int i = 0; i < 3; ++i)
                {
                  const Number col[3] = {v[1][i] + zeta[k] * v[5][i], v[2][i] + zeta[k] * v[6][i], v[4][i]};
                  for (unsigned int j = 0; j < 3; ++j)
                    L[i][j] = col[0] * Ji[0][j] + col[1] * Ji[1][j] + col[2] * Ji[2][j];
                }
              for (unsigned int q = 0; q < 6; ++q)
                de[k][q] = 0.5 * (L[row[q]][column[q]] + L[column[q]][row[q]]);
              const Number trace = de[k][0] + de[k][1] + de[k][2];
              volumetric_increment += dV * trace;
              // Elastic trial thickness stress, for the enhanced strain below.
              saved33[k] = from_lanes([&](const unsigned int l) { return batch.saved(g.p0[l] + k).stress[2][2]; });
              sigma33_sum += dV * (saved33[k] + lambda * trace + 2 * G * de[k][2]);
            }
          inverted = inverted || !(volume > 0.);
          for (unsigned int l = 0; l < W; ++l)
            if (computes(g, l) && lane_set(inverted, l))
              drop_inverted(g, l);
          volumetric_increment /= volume;
          const Number mean33 = sigma33_sum / volume;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              const Number trial = saved33[k] + lambda * (de[k][0] + de[k][1] + de[k][2]) + 2 * G * de[k][2];
              de[k][2] += (mean33 - trial) / M;
            }
          for (unsigned int l = 0; l < W; ++l)
            if (computes(g, l))
              {
                Scratch &s             = scratch[g.b0 + l];
                s.mid_volume           = Lane::get(volume, l);
                s.volumetric_increment = Lane::get(volumetric_increment, l);
                for (unsigned int k = 0; k < shell.thickness_points; ++k)
                  {
                    s.point_volume[k]          = Lane::get(point_volume[k], l);
                    SymmetricTensor<2, 3> &out = increments[g.p0[l] + k];
                    for (unsigned int q = 0; q < 6; ++q)
                      out.access_raw_entry(q) = Lane::get(de[k][q], l);
                  }
              }
        }

        /** Hourglass increments and stiffnesses (physical, rectangle). */
        void
        hourglass_setup(Group &g, const Number (&a)[8][3], const Number (&v)[8][3], const Number &volume)
        {
          Number J0i[3][3], q[4][3], h[n_hourglass];
          jacobian_inverse(a, 0., J0i);
          orthogonal_modes(v, a, J0i, q);
          const Number A = norm(a[1]), B = norm(a[2]), H = norm(a[4]);
          hourglass_measures(q, A, B, H, h);
          const Number V = shell.hourglass_scale * volume;
          const Number k[n_hourglass] = {V * E_plane / (3 * A * A), V * E_plane / (3 * B * B),
                                         V * E_plane / (9 * A * A), V * E_plane / (9 * B * B),
                                         V * G / 3,                 V * G / 3,
                                         V * M / (9 * H * H)};
          for (unsigned int l = 0; l < W; ++l)
            if (computes(g, l))
              for (unsigned int m = 0; m < n_hourglass; ++m)
                {
                  scratch[g.b0 + l].hourglass_increment[m] = Lane::get(h[m], l);
                  scratch[g.b0 + l].hourglass_stiffness[m] = Lane::get(k[m], l);
                }
        }

        /** Bulk viscosity from the mean volumetric rate, with the thickness 2 @p H as length (as the hexahedron). */
        void
        bulk_viscosity(Group &g, const Number &volume, const Number &volumetric_increment, const Number &H)
        {
          const Number rate = volumetric_increment / dt;
          Number       q    = 0.;
          if (settings.bulk_viscosity)
            {
              const Number rho =
                from_lanes([&](const unsigned int l) {
                  return elements.density[g.element[l]] * elements.reference_volume[g.element[l]];
                }) /
                volume;
              const Number l_q = 2 * H;
              const Number c   = lane_sqrt(M / rho);
              q = lane_select(rate < 0., rho * l_q * (settings.bulk_viscosity_quadratic * l_q * rate * rate -
                                                      settings.bulk_viscosity_linear * c * rate),
                              Number(0.));
            }
          for (unsigned int l = 0; l < W; ++l)
            if (computes(g, l))
              scratch[g.b0 + l].bulk_viscosity = Lane::get(q, l);
        }

        /** Stage 2: the material update at every thickness point of the batch. */
        void
        update_materials(const unsigned int first, const unsigned int n)
        {
          const auto start = std::chrono::steady_clock::now();
          batch.update(first, n, increments, scratch);
          totals.material_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }

        /** Thickness means (local frame) of an element's points, for failure and output. */
        struct Means
        {
          SymmetricTensor<2, 3> stress, plastic_strain;
          double                equivalent_plastic_strain = 0;
          Material::FailureMode failure                   = Material::FailureMode::none;
        };

        Means
        thickness_means(const Scratch &s, const Material::PointState *points) const
        {
          Means      means;
          double     mean_measure = 0;
          bool       point_fails  = false;
          const bool at_mean      = model.evaluates_failure_at_mean();
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              const double w = s.point_volume[k] / s.mid_volume;
              means.stress += w * points[k].stress;
              means.plastic_strain += w * points[k].plastic_strain;
              means.equivalent_plastic_strain += w * points[k].equivalent_plastic_strain;
              const double measure = model.failure_strain_measure(points[k]);
              mean_measure += w * measure;
              if (!at_mean)
                point_fails |=
                  model.failure_mode(Material::pressure(points[k].stress), measure) != Material::FailureMode::none;
            }
          means.failure = at_mean ?
                            model.failure_mode(Material::pressure(means.stress), mean_measure) :
                            (point_fails ? Material::FailureMode::plastic_strain : Material::FailureMode::none);
          return means;
        }

        /**
         * Stage 3, per element: @p e's failure, energies and hourglass
         * resultants; what the forces need goes to @p ending. Whether the
         * element still carries forces.
         */
        bool
        finish(const unsigned int e, const Scratch &s, Ending &ending)
        {
          const unsigned int    p0     = elements.first_point[e] - P0;
          Material::PointState *points = &elements.points[P0 + p0];
          const Means           means  = thickness_means(s, points);
          const bool            fails  = means.failure != Material::FailureMode::none;

          double stress_work = 0, plastic_work = 0;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              stress_work += s.point_volume[k] * 0.5 *
                             ((batch.saved(p0 + k).stress + (fails ? SymmetricTensor<2, 3>() : points[k].stress)) *
                              increments[p0 + k]);
              plastic_work +=
                s.point_volume[k] * (points[k].stress * (points[k].plastic_strain - batch.saved(p0 + k).plastic_strain));
            }
          elements.internal_energy[e] += stress_work;
          elements.plastic_energy[e] += plastic_work;

          // Hourglass measures' resultants, kept in the corotational frame.
          auto & stored         = elements.hourglass[e];
          double hourglass_work = 0;
          for (unsigned int m = 0; m < n_hourglass; ++m)
            {
              ending.Qh[m] = fails ? 0. : stored[m] + s.hourglass_stiffness[m] * s.hourglass_increment[m];
              hourglass_work += 0.5 * (stored[m] + ending.Qh[m]) * s.hourglass_increment[m];
              stored[m] = ending.Qh[m];
            }
          ending.q_new = fails ? 0. : s.bulk_viscosity;
          const double bulk_work =
            -0.5 * (elements.bulk_viscosity[e] + ending.q_new) * s.volumetric_increment * s.mid_volume;
          elements.bulk_viscosity[e] = ending.q_new;
          elements.hourglass_energy[e] += hourglass_work;
          totals.hourglass_work += hourglass_work;
          totals.bulk_viscosity_work += bulk_work;

          ending.forces = !fails;
          if (fails)
            fail(e, means.failure, points);
          else
            {
              ending.stress                    = means.stress;
              ending.plastic_strain            = means.plastic_strain;
              ending.equivalent_plastic_strain = means.equivalent_plastic_strain;
            }
          return ending.forces;
        }

        /** The element and its points carry no stress from now on; its energy leaves the active balance. */
        void
        fail(const unsigned int e, const Material::FailureMode failure, Material::PointState *points)
        {
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              points[k].failed = true;
              points[k].stress = SymmetricTensor<2, 3>();
            }
          fail_element(elements, e, failure, totals);
        }

        /** Whether lane @p l takes the last stage. */
        bool
        ends_with_forces(const Group &g, const unsigned int l) const
        {
          return computes(g, l) && ending[g.b0 + l].forces;
        }

        /**
         * Stage 3, per group: nodal forces on the end-of-step geometry and
         * frame, and each element's state (thickness means in global
         * components).
         */
        void
        forces_and_state(Group &g)
        {
          Number end_modes[8][3];
          for (unsigned int p = 0; p < 8; ++p)
            for (unsigned int c = 0; c < 3; ++c)
              end_modes[p][c] = from_lanes([&](const unsigned int l) { return scratch[g.b0 + l].end_modes[p][c]; });
          Number Q[3][3], a[8][3];
          local_frame(end_modes, Q);
          to_local(Q, end_modes, a);
          Number F[8][3];
          for (unsigned int p = 0; p < 8; ++p)
            for (unsigned int c = 0; c < 3; ++c)
              F[p][c] = 0.;
          const auto inverted = stress_resultants(g, a, F);
          hourglass_resultants(g, a, F);
          // Back to global components, then to the nodes.
          Number Fg[8][3], f[8][3];
          for (unsigned int p = 0; p < 8; ++p)
            for (unsigned int c = 0; c < 3; ++c)
              Fg[p][c] = Q[0][c] * F[p][0] + Q[1][c] * F[p][1] + Q[2][c] * F[p][2];
          Hexahedron::from_modes(Fg, f);

          Number local_stress[3][3], local_plastic[3][3];
          for (unsigned int q = 0; q < 6; ++q)
            {
              const unsigned int i = row[q], j = column[q];
              local_stress[i][j] = local_stress[j][i] =
                from_lanes([&](const unsigned int l) { return ending[g.b0 + l].stress.access_raw_entry(q); });
              local_plastic[i][j] = local_plastic[j][i] =
                from_lanes([&](const unsigned int l) { return ending[g.b0 + l].plastic_strain.access_raw_entry(q); });
            }
          Number stress[6], plastic_strain[6];
          for (unsigned int q = 0; q < 6; ++q)
            stress[q] = plastic_strain[q] = 0.;
          for (unsigned int q = 0; q < 6; ++q)
            for (unsigned int k = 0; k < 3; ++k)
              for (unsigned int m = 0; m < 3; ++m)
                {
                  stress[q] += Q[k][row[q]] * local_stress[k][m] * Q[m][column[q]];
                  plastic_strain[q] += Q[k][row[q]] * local_plastic[k][m] * Q[m][column[q]];
                }

          for (unsigned int l = 0; l < W; ++l)
            {
              if (!ends_with_forces(g, l))
                continue;
              const unsigned int e = g.element[l];
              if (lane_set(inverted, l))
                {
                  if (totals.inverted_element < 0)
                    totals.inverted_element = e;
                  continue;
                }
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int c = 0; c < 3; ++c)
                  nodal.force[elements.nodes[e][I] + c] -= Lane::get(f[I][c], l);
              Material::PointState &state = elements.states[e];
              for (unsigned int q = 0; q < 6; ++q)
                {
                  state.stress.access_raw_entry(q)         = Lane::get(stress[q], l);
                  state.plastic_strain.access_raw_entry(q) = Lane::get(plastic_strain[q], l);
                }
              state.equivalent_plastic_strain = ending[g.b0 + l].equivalent_plastic_strain;
            }
        }

        /**
         * F_p = Σ_k dV (σ - q I) J⁻ᵀ ∂φ_p/∂ξ on the modes, local frame: rows
         * of J⁻¹ (ζ-weighted for ξζ, ηζ). Which lanes' elements have turned
         * inside out.
         */
        auto
        stress_resultants(const Group &g, const Number (&a)[8][3], Number (&F)[8][3]) const
        {
          const Number q_new    = from_lanes([&](const unsigned int l) { return ending[g.b0 + l].q_new; });
          auto         inverted = Number(0.) > Number(0.);
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              Number       Ji[3][3];
              const Number det = jacobian_inverse(a, zeta[k], Ji);
              inverted         = inverted || !(det > 0.);
              const Number dV  = 4 * weight[k] * det;
              // The points' stresses, component by component (deal.II's
              // storage order: 11, 22, 33, 12, 13, 23).
              const double *stress[W];
              for (unsigned int l = 0; l < W; ++l)
                stress[l] = &elements.points[P0 + g.p0[l] + k].stress.access_raw_entry(0);
              Number S[3][3];
              for (unsigned int q = 0; q < 6; ++q)
                {
                  const Number sigma   = from_lanes([&](const unsigned int l) { return stress[l][q]; });
                  S[row[q]][column[q]] = S[column[q]][row[q]] = dV * (q < 3 ? Number(sigma - q_new) : sigma);
                }
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    const Number r = S[i][0] * Ji[c][0] + S[i][1] * Ji[c][1] + S[i][2] * Ji[c][2];
                    F[linear_mode[c]][i] += r;
                    if (c == 0)
                      F[5][i] += zeta[k] * r;
                    else if (c == 1)
                      F[6][i] += zeta[k] * r;
                  }
            }
          return inverted;
        }

        /**
         * Hourglass resultants on the orthogonal modes q3, q5, q6, q7
         * (conjugates of the measures) and, through q_p = ũ_p - L0 a_p, on
         * the linear modes.
         */
        void
        hourglass_resultants(const Group &g, const Number (&a)[8][3], Number (&F)[8][3]) const
        {
          Number Qh[n_hourglass];
          for (unsigned int m = 0; m < n_hourglass; ++m)
            Qh[m] = from_lanes([&](const unsigned int l) { return ending[g.b0 + l].Qh[m]; });
          Number J0i[3][3];
          jacobian_inverse(a, 0., J0i);
          const Number A = norm(a[1]), B = norm(a[2]), H = norm(a[4]);
          const Number Gq[4][3] = {{Qh[0], Qh[1], Qh[4] / A + Qh[5] / B},
                                   {Number(0.), Qh[5] / H, Number(0.)},
                                   {Qh[4] / H, Number(0.), Number(0.)},
                                   {Qh[2], Qh[3], Qh[6]}};
          constexpr unsigned int modes[4] = {3, 5, 6, 7};
          for (unsigned int m = 0; m < 4; ++m)
            {
              const unsigned int p = modes[m];
              Number             sc[3];
              for (unsigned int c = 0; c < 3; ++c)
                sc[c] = J0i[c][0] * a[p][0] + J0i[c][1] * a[p][1] + J0i[c][2] * a[p][2];
              for (unsigned int i = 0; i < 3; ++i)
                {
                  F[p][i] += Gq[m][i];
                  for (unsigned int c = 0; c < 3; ++c)
                    F[linear_mode[c]][i] -= sc[c] * Gq[m][i];
                }
            }
        }

        static constexpr unsigned int max_batch_points = batch_size * max_thickness_points;
        /** A symmetric tensor's six components (i <= j), in deal.II's storage order (access_raw_entry). */
        static constexpr unsigned int row[6]    = {0, 1, 2, 0, 0, 1};
        static constexpr unsigned int column[6] = {0, 1, 2, 1, 2, 2};

        const Material::Interface &       model;
        const ElementSettings &           settings;
        const SolidShellSettings &        shell;
        const double                      dt;
        const NodalView &                 nodal;
        ElementArrays &                   elements;
        const Material::ElasticConstants &elastic;
        const double                      M, lambda, G, E_plane;
        const bool                        finite;
        double                            zeta[max_thickness_points], weight[max_thickness_points];

        ShellBatchUpdate<batch_size>            batch;
        /** The batch's first point. */
        unsigned int                            P0 = 0;
        Group                                   groups[batch_size / W];
        // Zeroed: a lane past the end of a range reads, and discards, the
        // slots of elements it does not hold.
        Scratch                                 scratch[batch_size] = {};
        Ending                                  ending[batch_size]  = {};
        SymmetricTensor<2, 3>                   increments[max_batch_points];
        KernelTotals                            totals;
      };
    } // namespace


    KernelTotals
    compute_solid_shell_forces(const Material::Interface &model,
                               const ElementSettings &    settings,
                               const SolidShellSettings & shell,
                               const double               dt,
                               const NodalView &          nodal,
                               ElementArrays &            elements,
                               const unsigned int         begin,
                               const unsigned int         end)
    {
      return settings.vectorized ? ShellKernel<SimdLanes>(model, settings, shell, dt, nodal, elements).run(begin, end) :
                                   ShellKernel<double>(model, settings, shell, dt, nodal, elements).run(begin, end);
    }
  } // namespace Solver
} // namespace IceImpact
