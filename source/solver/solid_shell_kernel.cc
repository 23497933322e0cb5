#include <ice_impact/material/elastic_constants.h>
#include <ice_impact/solver/hexahedron.h>
#include <ice_impact/solver/solid_shell_kernel.h>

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

      /** σ : ε with both in local components. */
      double
      contract(const SymmetricTensor<2, 3> &a, const SymmetricTensor<2, 3> &b)
      {
        return a * b;
      }
    } // namespace




    namespace
    {
      /**
       * The kernel of compute_solid_shell_forces() for one range, in
       * batches of elements whose thickness points are contiguous: the
       * kinematics of each element in its corotational frame, one material
       * update for the batch's points (with the secant iterations that make
       * the thickness stress uniform), and each element's failure,
       * energies and nodal forces.
       */
      class ShellKernel
      {
      public:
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
          , stride(elements.history_stride)
        {
          SolidShell::gauss_rule(shell.thickness_points, zeta, weight);
          saved_history.resize(static_cast<std::size_t>(max_batch_points) * stride);
        }

        KernelTotals
        run(const unsigned int begin, const unsigned int end)
        {
          for (unsigned int first = begin; first < end; first += batch_size)
            {
              const unsigned int n = std::min(batch_size, end - first);
              save_batch(first, n);
              for (unsigned int b = 0; b < n; ++b)
                kinematics(first + b, scratch[b]);
              update_materials(first, n);
              for (unsigned int b = 0; b < n; ++b)
                if (scratch[b].active)
                  finish(first + b, scratch[b]);
            }
          return totals;
        }

      private:
        static const Material::ElasticConstants &
        elastic_constants(const Material::Interface &model)
        {
          const Material::ElasticConstants *elastic = model.isotropic_elasticity();
          AssertThrow(elastic != nullptr, dealii::ExcMessage("the solid-shell element needs a material model with "
                                                             "isotropic elasticity"));
          return *elastic;
        }

        /** The batch's points as they were at the step's start, for the secant iterations. */
        void
        save_batch(const unsigned int first, const unsigned int n)
        {
          const unsigned int last = first + n - 1;
          P0                      = elements.first_point[first];
          const unsigned int P1   = elements.first_point[last] + elements.n_points[last];
          n_pts                   = P1 - P0;
          AssertThrow(n_pts == n * shell.thickness_points, dealii::ExcMessage("solid-shell points are not contiguous"));
          std::copy(elements.points.begin() + P0, elements.points.begin() + P1, saved);
          std::copy(elements.point_history.begin() + static_cast<std::size_t>(P0) * stride,
                    elements.point_history.begin() + static_cast<std::size_t>(P1) * stride,
                    saved_history.begin());
        }

        /** Stage 1: kinematics of element @p e on the mid-step configuration, local frame. */
        void
        kinematics(const unsigned int e, Scratch &s)
        {
          const unsigned int p0 = elements.first_point[e] - P0;
          s.active              = !elements.states[e].failed;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            increments[p0 + k] = SymmetricTensor<2, 3>();
          if (!s.active)
            return;

          double X[8][3], du[8][3], x_mid[8][3];
          gather(nodal.reference_position, elements.nodes[e], X);
          gather(nodal.velocity, elements.nodes[e], du);
          double u[8][3] = {};
          if (finite)
            gather(nodal.displacement, elements.nodes[e], u);
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              {
                du[I][c] *= dt;
                x_mid[I][c] = finite ? X[I][c] + u[I][c] - 0.5 * du[I][c] : X[I][c];
              }
          double a_mid[8][3], du_modes[8][3];
          Hexahedron::to_modes(x_mid, a_mid);
          Hexahedron::to_modes(du, du_modes);
          for (unsigned int p = 0; p < 8; ++p)
            for (unsigned int c = 0; c < 3; ++c)
              s.end_modes[p][c] = finite ? a_mid[p][c] + 0.5 * du_modes[p][c] : a_mid[p][c];

          double Q[3][3], a[8][3], v[8][3];
          local_frame(a_mid, Q);
          to_local(Q, a_mid, a);
          to_local(Q, du_modes, v);
          if (!point_strains(s, a, v, p0))
            {
              if (totals.inverted_element < 0)
                totals.inverted_element = e;
              s.active = false;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                increments[p0 + k] = SymmetricTensor<2, 3>();
              return;
            }
          hourglass_setup(s, a, v);
          s.bulk_viscosity = bulk_viscosity(e, s, norm(a[4]));
        }

        /**
         * The strain increment at each thickness point (0, 0, ζ_k): L = [ũ1
         * + ζ ũ5, ũ2 + ζ ũ6, ũ4] J⁻¹, the ζ terms carry bending; then the
         * enhanced thickness strain Δε33 += d_k with Σ dV_k d_k = 0, chosen
         * so that the thickness stress is uniform through the thickness (its
         * mean is set by the element's thickness stretch): exact for an
         * elastic step, d_k = (σ̄33 - σ33_k)/M. False if the element has
         * turned inside out.
         */
        bool
        point_strains(Scratch &s, const double (&a)[8][3], const double (&v)[8][3], const unsigned int p0)
        {
          s.mid_volume           = 0;
          s.volumetric_increment = 0;
          double sigma33_sum     = 0;
          bool   inverted        = false;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              double       Ji[3][3];
              const double det = jacobian_inverse(a, zeta[k], Ji);
              if (!(det > 0))
                inverted = true;
              const double dV   = 4 * weight[k] * det;
              s.point_volume[k] = dV;
              s.mid_volume += dV;
              double L[3][3];
              for (unsigned int i = 0; i < 3; ++i)
                {
                  const double col[3] = {v[1][i] + zeta[k] * v[5][i], v[2][i] + zeta[k] * v[6][i], v[4][i]};
                  for (unsigned int j = 0; j < 3; ++j)
                    L[i][j] = col[0] * Ji[0][j] + col[1] * Ji[1][j] + col[2] * Ji[2][j];
                }
              SymmetricTensor<2, 3> &de = increments[p0 + k];
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = i; j < 3; ++j)
                  de[i][j] = 0.5 * (L[i][j] + L[j][i]);
              s.volumetric_increment += dV * dealii::trace(de);
              // Elastic trial thickness stress, for the enhanced strain below.
              sigma33_sum += dV * (saved[p0 + k].stress[2][2] + lambda * dealii::trace(de) + 2 * G * de[2][2]);
            }
          if (inverted || !(s.mid_volume > 0))
            return false;
          s.volumetric_increment /= s.mid_volume;
          const double mean33 = sigma33_sum / s.mid_volume;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              SymmetricTensor<2, 3> &de    = increments[p0 + k];
              const double           trial = saved[p0 + k].stress[2][2] + lambda * dealii::trace(de) + 2 * G * de[2][2];
              de[2][2] += (mean33 - trial) / M;
            }
          return true;
        }

        /** Hourglass increments and stiffnesses (physical, rectangle). */
        void
        hourglass_setup(Scratch &s, const double (&a)[8][3], const double (&v)[8][3]) const
        {
          double J0i[3][3], q[4][3];
          jacobian_inverse(a, 0., J0i);
          orthogonal_modes(v, a, J0i, q);
          const double A = norm(a[1]), B = norm(a[2]), H = norm(a[4]);
          hourglass_measures(q, A, B, H, s.hourglass_increment);
          const double V           = shell.hourglass_scale * s.mid_volume;
          s.hourglass_stiffness[0] = V * E_plane / (3 * A * A);
          s.hourglass_stiffness[1] = V * E_plane / (3 * B * B);
          s.hourglass_stiffness[2] = V * E_plane / (9 * A * A);
          s.hourglass_stiffness[3] = V * E_plane / (9 * B * B);
          s.hourglass_stiffness[4] = V * G / 3;
          s.hourglass_stiffness[5] = V * G / 3;
          s.hourglass_stiffness[6] = V * M / (9 * H * H);
        }

        /** Bulk viscosity from the mean volumetric rate, with the thickness 2 @p H as length (as the hexahedron). */
        double
        bulk_viscosity(const unsigned int e, const Scratch &s, const double H) const
        {
          const double rate = s.volumetric_increment / dt;
          if (!settings.bulk_viscosity || !(rate < 0))
            return 0;
          const double rho = elements.density[e] * elements.reference_volume[e] / s.mid_volume;
          const double l   = 2 * H;
          const double c   = std::sqrt(M / rho);
          return rho * l * (settings.bulk_viscosity_quadratic * l * rate * rate - settings.bulk_viscosity_linear * c * rate);
        }

        /** Stage 2: the material update at every thickness point of the batch, one call. */
        void
        update_materials(const unsigned int first, const unsigned int n)
        {
          const auto start = std::chrono::steady_clock::now();
          model.update_stresses(dealii::make_array_view(increments, increments + n_pts),
                                dealii::make_array_view(&elements.points[P0], &elements.points[P0] + n_pts),
                                {elements.point_history_row(P0), stride});
          if (shell.thickness_iterations > 0)
            for (unsigned int b = 0; b < n; ++b)
              if (scratch[b].active)
                uniform_thickness_stress(first + b, scratch[b]);
          totals.material_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }

        /**
         * Plastic points: the thickness stress is no longer linear in d_k;
         * secant iterations with the elastic modulus make it uniform.
         */
        void
        uniform_thickness_stress(const unsigned int e, const Scratch &s)
        {
          const unsigned int    p0      = elements.first_point[e] - P0;
          Material::PointState *points  = &elements.points[P0 + p0];
          bool                  plastic = false;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            plastic |= points[k].equivalent_plastic_strain > saved[p0 + k].equivalent_plastic_strain;
          if (!plastic)
            return;
          for (unsigned int it = 0; it < shell.thickness_iterations; ++it)
            {
              double mean = 0, scale = 0;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                {
                  mean += s.point_volume[k] * points[k].stress[2][2];
                  scale = std::max(scale, points[k].stress.norm());
                }
              mean /= s.mid_volume;
              double worst = 0;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                worst = std::max(worst, std::abs(points[k].stress[2][2] - mean));
              if (worst <= 1e-6 * scale)
                break;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                {
                  increments[p0 + k][2][2] -= (points[k].stress[2][2] - mean) / M;
                  points[k] = saved[p0 + k];
                }
              std::copy(saved_history.begin() + static_cast<std::size_t>(p0) * stride,
                        saved_history.begin() + static_cast<std::size_t>(p0 + shell.thickness_points) * stride,
                        elements.point_history.begin() + static_cast<std::size_t>(P0 + p0) * stride);
              model.update_stresses(dealii::make_array_view(increments + p0, increments + p0 + shell.thickness_points),
                                    dealii::make_array_view(points, points + shell.thickness_points),
                                    {elements.point_history_row(P0 + p0), stride});
            }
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
          Means  means;
          double mean_measure = 0;
          bool   point_fails  = false;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              const double w = s.point_volume[k] / s.mid_volume;
              means.stress += w * points[k].stress;
              means.plastic_strain += w * points[k].plastic_strain;
              means.equivalent_plastic_strain += w * points[k].equivalent_plastic_strain;
              const double measure = model.failure_strain_measure(points[k]);
              mean_measure += w * measure;
              if (!model.evaluates_failure_at_mean())
                point_fails |=
                  model.failure_mode(Material::pressure(points[k].stress), measure) != Material::FailureMode::none;
            }
          means.failure = model.evaluates_failure_at_mean() ?
                            model.failure_mode(Material::pressure(means.stress), mean_measure) :
                            (point_fails ? Material::FailureMode::plastic_strain : Material::FailureMode::none);
          return means;
        }

        /** Stage 3: element @p e's failure, energies, hourglass resultants and nodal forces. */
        void
        finish(const unsigned int e, const Scratch &s)
        {
          const unsigned int    p0     = elements.first_point[e] - P0;
          Material::PointState *points = &elements.points[P0 + p0];
          const Means           means  = thickness_means(s, points);
          const bool            fails  = means.failure != Material::FailureMode::none;

          double stress_work = 0, plastic_work = 0;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              stress_work += s.point_volume[k] * 0.5 *
                             contract(saved[p0 + k].stress + (fails ? SymmetricTensor<2, 3>() : points[k].stress),
                                      increments[p0 + k]);
              plastic_work +=
                s.point_volume[k] * contract(points[k].stress, points[k].plastic_strain - saved[p0 + k].plastic_strain);
            }
          elements.internal_energy[e] += stress_work;
          elements.plastic_energy[e] += plastic_work;

          // Hourglass measures' resultants, kept in the corotational frame.
          auto & stored         = elements.hourglass[e];
          double hourglass_work = 0;
          double Qh[n_hourglass];
          for (unsigned int m = 0; m < n_hourglass; ++m)
            {
              Qh[m] = fails ? 0. : stored[m] + s.hourglass_stiffness[m] * s.hourglass_increment[m];
              hourglass_work += 0.5 * (stored[m] + Qh[m]) * s.hourglass_increment[m];
              stored[m] = Qh[m];
            }
          const double q_new = fails ? 0. : s.bulk_viscosity;
          const double bulk_work =
            -0.5 * (elements.bulk_viscosity[e] + q_new) * s.volumetric_increment * s.mid_volume;
          elements.bulk_viscosity[e] = q_new;
          elements.hourglass_energy[e] += hourglass_work;
          totals.hourglass_work += hourglass_work;
          totals.bulk_viscosity_work += bulk_work;

          if (fails)
            fail(e, means.failure, points);
          else
            forces_and_state(e, s, points, Qh, q_new, means);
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

        /**
         * Nodal forces on the end-of-step geometry and frame, and the
         * element's state: thickness means in global components.
         */
        void
        forces_and_state(const unsigned int e, const Scratch &s, const Material::PointState *points,
                         const double (&Qh)[n_hourglass], const double q_new, const Means &means)
        {
          double Q[3][3], a[8][3];
          local_frame(s.end_modes, Q);
          to_local(Q, s.end_modes, a);
          double F[8][3] = {};
          if (!stress_resultants(a, points, q_new, F))
            {
              if (totals.inverted_element < 0)
                totals.inverted_element = e;
              return;
            }
          hourglass_resultants(a, Qh, F);
          // Back to global components, then to the nodes.
          double Fg[8][3], f[8][3];
          for (unsigned int p = 0; p < 8; ++p)
            for (unsigned int c = 0; c < 3; ++c)
              Fg[p][c] = Q[0][c] * F[p][0] + Q[1][c] * F[p][1] + Q[2][c] * F[p][2];
          Hexahedron::from_modes(Fg, f);
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              nodal.force[elements.nodes[e][I] + c] -= f[I][c];

          SymmetricTensor<2, 3> global_stress, global_plastic_strain;
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = i; j < 3; ++j)
              for (unsigned int k = 0; k < 3; ++k)
                for (unsigned int l = 0; l < 3; ++l)
                  {
                    global_stress[i][j] += Q[k][i] * means.stress[k][l] * Q[l][j];
                    global_plastic_strain[i][j] += Q[k][i] * means.plastic_strain[k][l] * Q[l][j];
                  }
          Material::PointState &state     = elements.states[e];
          state.stress                    = global_stress;
          state.plastic_strain            = global_plastic_strain;
          state.equivalent_plastic_strain = means.equivalent_plastic_strain;
        }

        /**
         * F_p = Σ_k dV (σ - q I) J⁻ᵀ ∂φ_p/∂ξ on the modes, local frame: rows
         * of J⁻¹ (ζ-weighted for ξζ, ηζ). False if the element has turned
         * inside out.
         */
        bool
        stress_resultants(const double (&a)[8][3], const Material::PointState *points, const double q_new,
                          double (&F)[8][3]) const
        {
          bool inverted = false;
          for (unsigned int k = 0; k < shell.thickness_points; ++k)
            {
              double       Ji[3][3];
              const double det = jacobian_inverse(a, zeta[k], Ji);
              inverted |= !(det > 0);
              const double dV = 4 * weight[k] * det;
              double       S[3][3];
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = 0; j < 3; ++j)
                  S[i][j] = dV * (points[k].stress[i][j] - (i == j ? q_new : 0.));
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    const double r = S[i][0] * Ji[c][0] + S[i][1] * Ji[c][1] + S[i][2] * Ji[c][2];
                    F[linear_mode[c]][i] += r;
                    if (c == 0)
                      F[5][i] += zeta[k] * r;
                    else if (c == 1)
                      F[6][i] += zeta[k] * r;
                  }
            }
          return !inverted;
        }

        /**
         * Hourglass resultants on the orthogonal modes q3, q5, q6, q7
         * (conjugates of the measures) and, through q_p = ũ_p - L0 a_p, on
         * the linear modes.
         */
        static void
        hourglass_resultants(const double (&a)[8][3], const double (&Qh)[n_hourglass], double (&F)[8][3])
        {
          double J0i[3][3];
          jacobian_inverse(a, 0., J0i);
          const double A = norm(a[1]), B = norm(a[2]), H = norm(a[4]);
          const double Gq[4][3] = {
            {Qh[0], Qh[1], Qh[4] / A + Qh[5] / B}, {0, Qh[5] / H, 0}, {Qh[4] / H, 0, 0}, {Qh[2], Qh[3], Qh[6]}};
          constexpr unsigned int modes[4] = {3, 5, 6, 7};
          for (unsigned int m = 0; m < 4; ++m)
            {
              const unsigned int p = modes[m];
              double             sc[3];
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

        const Material::Interface &       model;
        const ElementSettings &           settings;
        const SolidShellSettings &        shell;
        const double                      dt;
        const NodalView &                 nodal;
        ElementArrays &                   elements;
        const Material::ElasticConstants &elastic;
        const double                      M, lambda, G, E_plane;
        const bool                        finite;
        const unsigned int                stride;
        double                            zeta[max_thickness_points], weight[max_thickness_points];

        /** The batch's first point and number of points. */
        unsigned int                            P0 = 0, n_pts = 0;
        Scratch                                 scratch[batch_size];
        SymmetricTensor<2, 3>                   increments[max_batch_points];
        Material::PointState                    saved[max_batch_points];
        static thread_local std::vector<double> saved_history;
        KernelTotals                            totals;
      };

      thread_local std::vector<double> ShellKernel::saved_history;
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
      return ShellKernel(model, settings, shell, dt, nodal, elements).run(begin, end);
    }


  } // namespace Solver
} // namespace IceImpact
