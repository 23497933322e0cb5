// The fully integrated hexahedron (doc/formulation.md, "Fully integrated
// hexahedron"): eight Gauss points, each with its own material state, no
// hourglass modes to control, and the mean dilatation of Nagtegaal, Parks &
// Rice (1974) / Hughes (1980) so that plastic flow at constant volume does
// not lock. An element technology a user compares against the one-point
// hexahedron: same kinematics (Hughes-Winget on the mid-step
// configuration), bulk viscosity, failure on the element's mean state and
// tensile damage as the one-point kernel (element_kernel.cc).

#include <ice_impact/kinematics/objective_rotation.h>
#include <ice_impact/material/crack_band.h>
#include <ice_impact/solver/element_technology.h>
#include <ice_impact/solver/hexahedron.h>
#include <ice_impact/utilities/input_error.h>

#include <ice_impact/utilities/symmetric_lanes.h>
#include "tensile_damage.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    namespace
    {
      using dealii::SymmetricTensor;
      using SymmetricLanes::column;
      using SymmetricLanes::row;

      constexpr unsigned int n_gauss = 8;
      /** Elements handled together: one virtual material call per batch (256 points). */
      constexpr unsigned int batch_size = 32;

      /**
       * ∂N_I/∂ξ_a of the trilinear shape functions at the 2 x 2 x 2 Gauss
       * points ξ = ±1/√3 (weights 1); vertex I of deal.II's order sits at
       * ξ_a = ±1 by bit a of I, as does Gauss point k.
       */
      struct ReferenceGradients
      {
        double dN[n_gauss][8][3];

        ReferenceGradients()
        {
          const double g = 1. / std::sqrt(3.);
          for (unsigned int k = 0; k < n_gauss; ++k)
            for (unsigned int I = 0; I < 8; ++I)
              {
                double xi[3], s[3];
                for (unsigned int a = 0; a < 3; ++a)
                  {
                    xi[a] = (k >> a) & 1 ? g : -g;
                    s[a]  = (I >> a) & 1 ? 1. : -1.;
                  }
                for (unsigned int a = 0; a < 3; ++a)
                  dN[k][I][a] = s[a] * (1 + s[(a + 1) % 3] * xi[(a + 1) % 3]) * (1 + s[(a + 2) % 3] * xi[(a + 2) % 3]) / 8;
              }
        }
      };

      const ReferenceGradients reference;

      /** ∂N_I/∂x at Gauss point @p k of the element with nodes @p x; returns det J (the point's volume). */
      double
      spatial_gradients(const double (&x)[8][3], const unsigned int k, double (&grad)[8][3])
      {
        double J[3][3] = {};
        for (unsigned int I = 0; I < 8; ++I)
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int a = 0; a < 3; ++a)
              J[i][a] += x[I][i] * reference.dN[k][I][a];
        const double c00 = J[1][1] * J[2][2] - J[1][2] * J[2][1];
        const double c01 = J[1][2] * J[2][0] - J[1][0] * J[2][2];
        const double c02 = J[1][0] * J[2][1] - J[1][1] * J[2][0];
        const double det = J[0][0] * c00 + J[0][1] * c01 + J[0][2] * c02;
        // (J⁻¹)_{a i}: the cofactors over det.
        const double Ji[3][3] = {{c00, J[0][2] * J[2][1] - J[0][1] * J[2][2], J[0][1] * J[1][2] - J[0][2] * J[1][1]},
                                 {c01, J[0][0] * J[2][2] - J[0][2] * J[2][0], J[0][2] * J[1][0] - J[0][0] * J[1][2]},
                                 {c02, J[0][1] * J[2][0] - J[0][0] * J[2][1], J[0][0] * J[1][1] - J[0][1] * J[1][0]}};
        const double inverse_det = 1. / det;
        for (unsigned int I = 0; I < 8; ++I)
          for (unsigned int i = 0; i < 3; ++i)
            grad[I][i] = inverse_det * (reference.dN[k][I][0] * Ji[0][i] + reference.dN[k][I][1] * Ji[1][i] +
                                        reference.dN[k][I][2] * Ji[2][i]);
        return det;
      }

      void
      to_components(const SymmetricTensor<2, 3> &t, double (&c)[6])
      {
        for (unsigned int k = 0; k < 6; ++k)
          c[k] = t.access_raw_entry(k);
      }

      /** Per element, from the kinematic stage to the force stage. */
      struct Scratch
      {
        bool   active;
        bool   had_released_stress;
        double point_volume[n_gauss];
        double mid_volume;
        /** Mean volumetric strain increment (each point's, with the mean dilatation). */
        double volumetric_increment;
        double x_end[8][3];
        double bulk_viscosity;
      };

      /**
       * The kernel of one range in batches: each element's kinematics at
       * its eight points, one material update for the batch's points, and
       * each element's failure, energies and nodal forces.
       */
      class FullKernel
      {
      public:
        FullKernel(const Material::Interface &model, const ElementSettings &settings, const bool mean_dilatation,
                   const double dt, const NodalView &nodal, ElementArrays &elements)
          : model(model)
          , settings(settings)
          , mean_dilatation(mean_dilatation)
          , dt(dt)
          , nodal(nodal)
          , elements(elements)
          , finite(settings.finite_deformation)
          , stride(elements.history_stride)
          , crack_band(model)
          , nonlocal(model.nonlocal_failure_length() > 0)
          , nonlocal_strain(nonlocal && model.nonlocal_failure_strain())
          , release_flag(model.stress_release_flag())
          , tracks_release(release_flag != dealii::numbers::invalid_unsigned_int)
        {}

        KernelTotals
        run(const unsigned int begin, const unsigned int end)
        {
          for (unsigned int first = begin; first < end; first += batch_size)
            {
              const unsigned int n = std::min(batch_size, end - first);
              P0                   = elements.first_point[first];
              AssertThrow(elements.first_point[first + n - 1] == P0 + (n - 1) * n_gauss &&
                            elements.n_points[first + n - 1] == n_gauss,
                          dealii::ExcMessage("the Gauss points of a range are not contiguous"));
              for (unsigned int b = 0; b < n; ++b)
                kinematics(first + b, scratch[b]);
              const auto start = std::chrono::steady_clock::now();
              model.update_stresses(dealii::make_array_view(increments, increments + n * n_gauss),
                                    dealii::make_array_view(&elements.points[P0], &elements.points[P0] + n * n_gauss),
                                    {elements.point_history_row(P0), stride});
              totals.material_seconds +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
              for (unsigned int b = 0; b < n; ++b)
                if (scratch[b].active)
                  finish(first + b, scratch[b]);
            }
          return totals;
        }

      private:
        bool
        released(const unsigned int point)
        {
          return tracks_release && elements.point_history_row(point)[release_flag] != 0.;
        }

        /**
         * Stage 1: the velocity gradient at each point of the mid-step
         * configuration, L_k = Σ_I Δu_I ⊗ ∇N_I, with its trace replaced by
         * the element's mean (B-bar); the points' old stress and plastic
         * strain rotated with the material (Hughes-Winget).
         */
        void
        kinematics(const unsigned int e, Scratch &s)
        {
          const unsigned int p0 = elements.first_point[e] - P0;
          for (unsigned int k = 0; k < n_gauss; ++k)
            increments[p0 + k] = SymmetricTensor<2, 3>();
          s.active = !elements.states[e].failed;
          if (!s.active)
            return;
          double X[8][3], du[8][3], u[8][3] = {}, x_mid[8][3];
          gather(nodal.reference_position, elements.nodes[e], X);
          gather(nodal.velocity, elements.nodes[e], du);
          if (finite)
            gather(nodal.displacement, elements.nodes[e], u);
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              {
                du[I][c] *= dt;
                x_mid[I][c]  = finite ? X[I][c] + u[I][c] - 0.5 * du[I][c] : X[I][c];
                s.x_end[I][c] = finite ? X[I][c] + u[I][c] : X[I][c];
              }
          double L[n_gauss][3][3];
          s.mid_volume = 0;
          double volume_change = 0;
          for (unsigned int k = 0; k < n_gauss; ++k)
            {
              double grad[8][3];
              s.point_volume[k] = spatial_gradients(x_mid, k, grad);
              if (!(s.point_volume[k] > 0))
                {
                  if (totals.inverted_element < 0)
                    totals.inverted_element = e;
                  s.active = false;
                  return;
                }
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = 0; j < 3; ++j)
                  {
                    L[k][i][j] = 0;
                    for (unsigned int I = 0; I < 8; ++I)
                      L[k][i][j] += du[I][i] * grad[I][j];
                  }
              s.mid_volume += s.point_volume[k];
              volume_change += s.point_volume[k] * (L[k][0][0] + L[k][1][1] + L[k][2][2]);
            }
          s.volumetric_increment = volume_change / s.mid_volume;
          s.had_released_stress  = false;
          for (unsigned int k = 0; k < n_gauss; ++k)
            {
              if (mean_dilatation)
                {
                  const double shift = (s.volumetric_increment - (L[k][0][0] + L[k][1][1] + L[k][2][2])) / 3.;
                  for (unsigned int i = 0; i < 3; ++i)
                    L[k][i][i] += shift;
                }
              SymmetricTensor<2, 3> &de = increments[p0 + k];
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = i; j < 3; ++j)
                  de[i][j] = 0.5 * (L[k][i][j] + L[k][j][i]);
              Material::PointState &point = elements.points[P0 + p0 + k];
              if (finite)
                {
                  double R[3][3];
                  Kinematics::cayley_rotation(L[k], R);
                  Kinematics::rotate_in_place(point.stress, R);
                  Kinematics::rotate_in_place(point.plastic_strain, R);
                }
              old_stress[p0 + k]         = point.stress;
              old_plastic_strain[p0 + k] = point.plastic_strain;
              s.had_released_stress      = s.had_released_stress || released(P0 + p0 + k);
            }
          s.bulk_viscosity = settings.bulk_viscosity ? bulk_viscosity(e, s, x_mid) : 0.;
        }

        /**
         * LS-DYNA's q from the mean volumetric rate, with the length V /
         * (largest mid-section) of the one-point hexahedron (element_kernel.cc).
         */
        double
        bulk_viscosity(const unsigned int e, const Scratch &s, const double (&x_mid)[8][3]) const
        {
          const double rate = s.volumetric_increment / dt;
          if (!(rate < 0))
            return 0;
          double a[8][3], g[8][3];
          Hexahedron::to_modes(x_mid, a);
          const double V               = Hexahedron::volume_gradient(a, g);
          double       largest_section = 0;
          for (const unsigned int p : {1u, 2u, 4u})
            largest_section = std::max(largest_section, g[p][0] * g[p][0] + g[p][1] * g[p][1] + g[p][2] * g[p][2]);
          const double length = 2. * V / std::sqrt(largest_section);
          const double rho    = elements.density[e] * elements.reference_volume[e] / V;
          const double c      = std::sqrt(model.p_wave_modulus() / rho);
          return rho * length *
                 (settings.bulk_viscosity_quadratic * length * rate * rate - settings.bulk_viscosity_linear * c * rate);
        }

        /**
         * Stage 3: the element's mean state (what failure, output and
         * erosion read), its failure and damage, energies, and the nodal
         * forces of its faded stresses.
         */
        void
        finish(const unsigned int e, const Scratch &s)
        {
          const unsigned int    p0     = elements.first_point[e] - P0;
          Material::PointState *points = &elements.points[P0 + p0];
          Material::PointState &mean   = elements.states[e];
          mean.stress                  = SymmetricTensor<2, 3>();
          mean.plastic_strain          = SymmetricTensor<2, 3>();
          mean.equivalent_plastic_strain = 0;
          bool released_now              = false;
          for (unsigned int k = 0; k < n_gauss; ++k)
            {
              const double w = s.point_volume[k] / s.mid_volume;
              mean.stress += w * points[k].stress;
              mean.plastic_strain += w * points[k].plastic_strain;
              mean.equivalent_plastic_strain += w * points[k].equivalent_plastic_strain;
              released_now = released_now || released(P0 + p0 + k);
            }

          // The failure test of the one-point kernel, on the mean state.
          Material::FailureMode failure = TensileDamage::element_failure(model, elements, e, nonlocal, nonlocal_strain);
          const double fade_old[1] = {elements.fade[e]};
          const double fade_new[1] = {TensileDamage::grown_damage(model, crack_band, elements, e, dt, failure)};
          const bool   fails       = failure != Material::FailureMode::none;

          double stress_work = 0, plastic_work = 0, fade_dissipation = 0;
          double acting[n_gauss][6];
          for (unsigned int k = 0; k < n_gauss; ++k)
            {
              double old[6], now[6], plastic_change[6], increment[6];
              to_components(old_stress[p0 + k], old);
              to_components(points[k].stress, now);
              to_components(points[k].plastic_strain - old_plastic_strain[p0 + k], plastic_change);
              to_components(increments[p0 + k], increment);
              if (fade_new[0] > 0)
                {
                  double dissipation[1] = {0};
                  TensileDamage::apply_fade<double>(model, fade_old, fade_new, s.point_volume[k], old, now,
                                                    dissipation);
                  fade_dissipation += dissipation[0];
                }
              double sum[6];
              for (unsigned int c = 0; c < 6; ++c)
                {
                  sum[c]       = 0.5 * s.point_volume[k] * (old[c] + (fails ? 0. : now[c]));
                  acting[k][c] = now[c];
                }
              stress_work += SymmetricLanes::contract(sum, increment);
              plastic_work += s.point_volume[k] * SymmetricLanes::contract(now, plastic_change);
            }
          const double q_new = fails ? 0. : s.bulk_viscosity;
          totals.bulk_viscosity_work +=
            -0.5 * (elements.bulk_viscosity[e] + q_new) * s.volumetric_increment * s.mid_volume;
          elements.bulk_viscosity[e] = q_new;
          elements.internal_energy[e] += stress_work;
          elements.plastic_energy[e] += plastic_work + fade_dissipation;
          elements.fade[e] = fade_new[0];
          // A crack that released the stress now dissipates the element's
          // elastic energy (as in the one-point kernel).
          if (released_now && !s.had_released_stress)
            elements.plastic_energy[e] = elements.internal_energy[e];
          if (fails)
            {
              for (unsigned int k = 0; k < n_gauss; ++k)
                {
                  points[k].failed = true;
                  points[k].stress = SymmetricTensor<2, 3>();
                }
              fail_element(elements, e, failure, totals);
            }
          else
            nodal_forces(e, s, acting, q_new);
        }

        /**
         * f_I = Σ_k V_k [dev σ_k ∇N_I + (σ_m,k - q) ∇̄N_I] on the
         * end-of-step configuration, ∇̄N_I the volume mean of ∇N_I
         * (B-bar's transpose); without mean dilatation (σ_k - q I) ∇N_I.
         */
        void
        nodal_forces(const unsigned int e, const Scratch &s, const double (&acting)[n_gauss][6], const double q)
        {
          double grad[n_gauss][8][3], volume[n_gauss], V = 0;
          for (unsigned int k = 0; k < n_gauss; ++k)
            {
              volume[k] = spatial_gradients(s.x_end, k, grad[k]);
              if (!(volume[k] > 0))
                {
                  if (totals.inverted_element < 0)
                    totals.inverted_element = e;
                  return;
                }
              V += volume[k];
            }
          double mean_grad[8][3] = {};
          if (mean_dilatation)
            for (unsigned int k = 0; k < n_gauss; ++k)
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int i = 0; i < 3; ++i)
                  mean_grad[I][i] += volume[k] / V * grad[k][I][i];
          double f[8][3] = {};
          for (unsigned int k = 0; k < n_gauss; ++k)
            {
              double S[3][3];
              for (unsigned int c = 0; c < 6; ++c)
                S[row[c]][column[c]] = S[column[c]][row[c]] = volume[k] * acting[k][c];
              // V_k σ_m,k: taken out of the diagonal and applied through ∇̄N_I.
              const double mean_part  = mean_dilatation ? (S[0][0] + S[1][1] + S[2][2]) / 3. : volume[k] * q;
              const double volumetric = mean_part - volume[k] * q;
              for (unsigned int i = 0; i < 3; ++i)
                S[i][i] -= mean_part;
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int i = 0; i < 3; ++i)
                  {
                    f[I][i] += S[i][0] * grad[k][I][0] + S[i][1] * grad[k][I][1] + S[i][2] * grad[k][I][2];
                    if (mean_dilatation)
                      f[I][i] += volumetric * mean_grad[I][i];
                  }
            }
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              nodal.force[elements.nodes[e][I] + c] -= f[I][c];
        }

        const Material::Interface &model;
        const ElementSettings &    settings;
        const bool                 mean_dilatation;
        const double               dt;
        const NodalView &          nodal;
        ElementArrays &            elements;
        const bool                 finite;
        const unsigned int         stride;
        const Material::CrackBand  crack_band;
        const bool                 nonlocal;
        const bool                 nonlocal_strain;
        const unsigned int         release_flag;
        const bool                 tracks_release;

        /** The batch's first point. */
        unsigned int          P0 = 0;
        Scratch               scratch[batch_size];
        SymmetricTensor<2, 3> increments[batch_size * n_gauss];
        SymmetricTensor<2, 3> old_stress[batch_size * n_gauss];
        SymmetricTensor<2, 3> old_plastic_strain[batch_size * n_gauss];
        KernelTotals          totals;
      };


      /**
       * Hexahedra integrated at 2 x 2 x 2 Gauss points ('Element/Fully
       * integrated hexahedron'): no hourglass modes, eight material
       * states per element.
       */
      class FullyIntegratedHexahedron : public ElementTechnology
      {
      public:
        static void
        declare_parameters(dealii::ParameterHandler &prm)
        {
          const ScopedSubsection scope(prm, "Fully integrated hexahedron");
          prm.declare_entry("Mean dilatation", "true", dealii::Patterns::Bool(),
                            "Replace the volumetric strain of each Gauss point by the element's "
                            "mean (B-bar; Nagtegaal, Parks & Rice 1974, Hughes 1980), so that "
                            "plastic flow at constant volume and nearly incompressible "
                            "elasticity do not lock. false: every strain component at every "
                            "point, which locks in such flow.");
          prm.declare_entry("Partition weight", "8", dealii::Patterns::Double(0.01),
                            "Work of one element per step relative to a one-point hexahedron, "
                            "for the balance of the MPI ranks: measured 5.9 on the README "
                            "default and 9.7 on the block benchmark, where every point is "
                            "plastic (doc/benchmarks.md, 'Fully integrated hexahedron').");
        }

        void
        parse_parameters(dealii::ParameterHandler &prm) override
        {
          const ScopedSubsection scope(prm, "Fully integrated hexahedron");
          mean_dilatation = prm.get_bool("Mean dilatation");
          weight          = get_number(prm, "Partition weight");
        }

        unsigned int
        points_per_element() const override
        {
          return n_gauss;
        }

        double
        partition_weight() const override
        {
          return weight;
        }

        KernelTotals
        internal_forces(const Material::Interface &model, const ElementSettings &settings, const double time_step,
                        const NodalView &nodal, ElementArrays &elements, const unsigned int begin,
                        const unsigned int end) const override
        {
          return FullKernel(model, settings, mean_dilatation, time_step, nodal, elements).run(begin, end);
        }

        /** The one-point hexahedron's l / c: the element's lowest-order dilatation bounds both. */
        double
        stable_time_step(const Material::Interface &model, const NodalView &nodal, const ElementArrays &elements,
                         const unsigned int begin, const unsigned int end,
                         const bool current_configuration) const override
        {
          return Solver::stable_time_step(model, nodal, elements, begin, end, current_configuration);
        }

      private:
        bool   mean_dilatation = true;
        double weight          = 8;
      };
    } // namespace
  }   // namespace Solver
} // namespace IceImpact

ICE_IMPACT_REGISTER_ELEMENT_TECHNOLOGY(
  IceImpact::Solver::FullyIntegratedHexahedron, "fully integrated hexahedron",
  "hexahedra integrated at 2 x 2 x 2 Gauss points with the mean dilatation (B-bar), eight "
  "material states each and no hourglass modes; 6 to 10 times the one-point cost "
  "('Element/Fully integrated hexahedron'; doc/formulation.md, 'Fully integrated hexahedron').")
