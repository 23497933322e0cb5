#include <ice_impact/kinematics/objective_rotation.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/hexahedron.h>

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
      using dealii::Tensor;

      /** Elements handled together: one virtual material call per batch. */
      constexpr unsigned int batch_size = 64;

      /** Per-element quantities carried from the kinematic stage to the force stage. */
      struct Scratch
      {
        SymmetricTensor<2, 3> strain_increment;
        SymmetricTensor<2, 3> rotated_old_stress;
        SymmetricTensor<2, 3> rotated_old_plastic_strain;
        bool                  had_released_stress;
        double                rotation[3][3];
        double                end_modes[8][3];
        double                hourglass_increment[4][3];
        double                mid_volume;
        double                hourglass_stiffness;
        double                bulk_viscosity;
        bool                  active;
      };
    } // namespace


    KernelTotals
    compute_internal_forces(const Material::Interface &model,
                            const ElementSettings &    settings,
                            const double               dt,
                            const NodalView &          nodal,
                            ElementArrays &            elements,
                            const unsigned int         begin,
                            const unsigned int         end)
    {
      KernelTotals                                 totals;
      Scratch                                      scratch[batch_size];
      SymmetricTensor<2, 3>                        increments[batch_size];
      const double                                 wave_modulus = model.p_wave_modulus();
      const bool                                   finite       = settings.finite_deformation;
      // The model's crack flag, if it has one (a virtual call per range, not per point).
      const unsigned int release_flag   = model.stress_release_flag();
      const bool         tracks_release = release_flag != dealii::numbers::invalid_unsigned_int;

      for (unsigned int first = begin; first < end; first += batch_size)
        {
          const unsigned int n = std::min(batch_size, end - first);

          // Stage 1: kinematics on the mid-step configuration.
          for (unsigned int b = 0; b < n; ++b)
            {
              const unsigned int e  = first + b;
              Scratch &          s  = scratch[b];
              Material::PointState &state = elements.states[e];
              s.active = !state.failed;
              increments[b] = SymmetricTensor<2, 3>();
              if (!s.active)
                continue;

              double X[8][3], du[8][3];
              gather(nodal.reference_position, elements.nodes[e], X);
              gather(nodal.velocity, elements.nodes[e], du);
              double x_mid[8][3];
              if (finite)
                {
                  double u[8][3];
                  gather(nodal.displacement, elements.nodes[e], u);
                  for (unsigned int I = 0; I < 8; ++I)
                    for (unsigned int c = 0; c < 3; ++c)
                      {
                        du[I][c] *= dt;
                        x_mid[I][c] = X[I][c] + u[I][c] - 0.5 * du[I][c];
                      }
                }
              else
                for (unsigned int I = 0; I < 8; ++I)
                  for (unsigned int c = 0; c < 3; ++c)
                    {
                      du[I][c] *= dt;
                      x_mid[I][c] = X[I][c];
                    }

              double a_mid[8][3], du_modes[8][3], g[8][3];
              Hexahedron::to_modes(x_mid, a_mid);
              Hexahedron::to_modes(du, du_modes);
              const double V_mid = Hexahedron::volume_gradient(a_mid, g);
              s.mid_volume       = V_mid;
              if (!(V_mid > 0))
                {
                  if (totals.inverted_element < 0)
                    totals.inverted_element = e;
                  s.active = false;
                  continue;
                }

              // L = ∂Δu/∂x_mid = (1/V) Σ_p Δũ_p ⊗ g_p.
              double L[3][3] = {};
              for (const unsigned int p : Hexahedron::gradient_modes)
                for (unsigned int i = 0; i < 3; ++i)
                  for (unsigned int j = 0; j < 3; ++j)
                    L[i][j] += du_modes[p][i] * g[p][j];
              const double inverse_volume = 1. / V_mid;
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = 0; j < 3; ++j)
                  L[i][j] *= inverse_volume;

              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = i; j < 3; ++j)
                  s.strain_increment[i][j] = 0.5 * (L[i][j] + L[j][i]);
              if (finite)
                {
                  Kinematics::cayley_rotation(L, s.rotation);
                  Kinematics::rotate_in_place(state.stress, s.rotation);
                  Kinematics::rotate_in_place(state.plastic_strain, s.rotation);
                }
              else
                for (unsigned int i = 0; i < 3; ++i)
                  for (unsigned int j = 0; j < 3; ++j)
                    s.rotation[i][j] = (i == j);
              s.rotated_old_stress         = state.stress;
              s.rotated_old_plastic_strain = state.plastic_strain;
              s.had_released_stress =
                tracks_release && elements.history_row(e)[release_flag] != 0.;
              increments[b]        = s.strain_increment;

              // Hourglass increments Δq_α = 8 (Δũ_α - L a_α): orthogonal to
              // every linear field, so they vanish in the patch test.
              double gg = 0;
              for (const unsigned int p : Hexahedron::gradient_modes)
                gg += g[p][0] * g[p][0] + g[p][1] * g[p][1] + g[p][2] * g[p][2];
              s.hourglass_stiffness = settings.hourglass_coefficient * wave_modulus * gg * inverse_volume / 64.;
              for (unsigned int m = 0; m < 4; ++m)
                {
                  const unsigned int p = Hexahedron::hourglass_modes[m];
                  for (unsigned int i = 0; i < 3; ++i)
                    s.hourglass_increment[m][i] =
                      8. * (du_modes[p][i] -
                            (L[i][0] * a_mid[p][0] + L[i][1] * a_mid[p][1] + L[i][2] * a_mid[p][2]));
                }

              // End-of-step geometry: modes are linear, a_end = a_mid + ½ Δũ.
              for (unsigned int p = 0; p < 8; ++p)
                for (unsigned int c = 0; c < 3; ++c)
                  s.end_modes[p][c] = finite ? a_mid[p][c] + 0.5 * du_modes[p][c] : a_mid[p][c];

              // Bulk viscosity from the volumetric strain rate (compression only).
              s.bulk_viscosity = 0;
              const double rate = dealii::trace(s.strain_increment) / dt;
              if (settings.bulk_viscosity && rate < 0)
                {
                  const double rho = elements.density[e] * elements.reference_volume[e] / V_mid;
                  // Length across the thinnest direction, V / (largest face
                  // area), the length of the stable time step: with V^(1/3)
                  // a thin element would be damped beyond the limit that
                  // the time step allows for (LS-DYNA's Q = C_l c term).
                  // For the linear modes p = ξ, η, ζ, |∂V/∂a_p| is twice the
                  // area of the mid-section normal to p (exact for a
                  // parallelepiped).
                  double largest_section = 0;
                  for (const unsigned int p : {1u, 2u, 4u})
                    largest_section = std::max(largest_section,
                                               g[p][0] * g[p][0] + g[p][1] * g[p][1] + g[p][2] * g[p][2]);
                  const double l   = 2 * V_mid / std::sqrt(largest_section);
                  const double c   = std::sqrt(wave_modulus / rho);
                  s.bulk_viscosity = rho * l *
                                     (settings.bulk_viscosity_quadratic * l * rate * rate -
                                      settings.bulk_viscosity_linear * c * rate);
                }
            }

          // Stage 2: the material update, one call for the batch.
          const auto start = std::chrono::steady_clock::now();
          model.update_stresses(dealii::make_array_view(increments, increments + n),
                                dealii::make_array_view(&elements.states[first],
                                                        &elements.states[first] + n),
                                elements.history_view(first));
          totals.material_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

          // Stage 3: failure, hourglass forces, nodal forces, energies.
          for (unsigned int b = 0; b < n; ++b)
            {
              const unsigned int    e     = first + b;
              Scratch &             s     = scratch[b];
              Material::PointState &state = elements.states[e];
              if (!s.active)
                continue;

              const Material::FailureMode failure =
                model.failure_mode(Material::pressure(state.stress),
                                   model.failure_strain_measure(state));
              const bool fails = failure != Material::FailureMode::none;
              // Trapezoidal work over the step of the stress, the hourglass
              // forces Q_α and the bulk viscosity q: each acted with its old
              // value in the forces at the start of the step and acts with its
              // new value at the end -- except in an element failing now,
              // which exerts no end-of-step force (so only the old values work,
              // consistent with the nodal forces actually applied).
              elements.internal_energy[e] +=
                s.mid_volume * 0.5 *
                (s.rotated_old_stress + (fails ? SymmetricTensor<2, 3>() : state.stress)) *
                s.strain_increment;
              // Q_α ← R Q_α + k Δq_α (rotated with the material, Hughes-Winget).
              double Q[4][3];
              auto & stored = elements.hourglass[e];
              double hourglass_work = 0;
              for (unsigned int m = 0; m < 4; ++m)
                for (unsigned int i = 0; i < 3; ++i)
                  {
                    double rotated = 0;
                    for (unsigned int j = 0; j < 3; ++j)
                      rotated += s.rotation[i][j] * stored[3 * m + j];
                    Q[m][i] = fails ? 0. : rotated + s.hourglass_stiffness * s.hourglass_increment[m][i];
                    hourglass_work += 0.5 * (rotated + Q[m][i]) * s.hourglass_increment[m][i];
                    stored[3 * m + i] = Q[m][i];
                  }
              const double q_new = fails ? 0. : s.bulk_viscosity;
              const double bulk_work = -0.5 * (elements.bulk_viscosity[e] + q_new) *
                                       dealii::trace(s.strain_increment) * s.mid_volume;
              elements.bulk_viscosity[e] = q_new;
              // Plastic dissipation: V σ_{n+1}:Δεp with the model's plastic
              // strain increment (backward Euler, like the return mappings),
              // so that an elastic material dissipates exactly nothing and
              // the rest of the stress work -- including the small mismatch
              // between the hypoelastic rate update and ½ σ:C⁻¹:σ -- stays
              // elastic (doc/formulation.md, "Energy account"). Ice that
              // cracks now (Tensile failure = pressure only) releases its
              // stress without plastic strain (the model's stress release
              // flag, Material::Interface::stress_release_flag()): its whole
              // elastic energy is dissipated by the crack.
              elements.plastic_energy[e] +=
                s.mid_volume * (state.stress * (state.plastic_strain - s.rotated_old_plastic_strain));
              if (tracks_release && elements.history_row(e)[release_flag] != 0. &&
                  !s.had_released_stress)
                elements.plastic_energy[e] = elements.internal_energy[e];
              elements.hourglass_energy[e] += hourglass_work;
              totals.hourglass_work += hourglass_work;
              totals.bulk_viscosity_work += bulk_work;

              if (fails)
                {
                  totals.failed_in_tension += failure == Material::FailureMode::tension;
                  // A failed element carries no stress from now on; its
                  // internal and hourglass energy leave the active balance for
                  // the eroded term.
                  state.failed = true;
                  state.stress = SymmetricTensor<2, 3>();
                  totals.eroded_internal += elements.internal_energy[e] + elements.hourglass_energy[e];
                  totals.hourglass_work -= elements.hourglass_energy[e];
                  elements.internal_energy[e]  = 0;
                  elements.hourglass_energy[e] = 0;
                  elements.plastic_energy[e]   = 0;
                  ++totals.newly_failed;
                  continue;
                }

              double g[8][3];
              const double V = Hexahedron::volume_gradient(s.end_modes, g);
              if (!(V > 0))
                {
                  if (totals.inverted_element < 0)
                    totals.inverted_element = e;
                  continue;
                }
              // Stress used for the forces: σ - q I; hourglass part enters as
              // T = Σ_α Q_α ⊗ a_α (F_p = (σ - 8T/V) g_p) plus 8 Q_α on mode α.
              double S[3][3];
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = 0; j < 3; ++j)
                  S[i][j] = state.stress[i][j] - (i == j ? s.bulk_viscosity : 0.);
              const double hourglass_factor = 8. / V;
              for (unsigned int m = 0; m < 4; ++m)
                {
                  const unsigned int p = Hexahedron::hourglass_modes[m];
                  for (unsigned int i = 0; i < 3; ++i)
                    for (unsigned int j = 0; j < 3; ++j)
                      S[i][j] -= hourglass_factor * Q[m][i] * s.end_modes[p][j];
                }
              double F[8][3] = {};
              for (const unsigned int p : Hexahedron::gradient_modes)
                for (unsigned int i = 0; i < 3; ++i)
                  F[p][i] = S[i][0] * g[p][0] + S[i][1] * g[p][1] + S[i][2] * g[p][2];
              for (unsigned int m = 0; m < 4; ++m)
                for (unsigned int i = 0; i < 3; ++i)
                  F[Hexahedron::hourglass_modes[m]][i] += 8. * Q[m][i];
              double f[8][3];
              Hexahedron::from_modes(F, f);
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int c = 0; c < 3; ++c)
                  nodal.force[elements.nodes[e][I] + c] -= f[I][c];
            }
        }
      return totals;
    }


    double
    stable_time_step(const Material::Interface &model,
                     const NodalView &          nodal,
                     const ElementArrays &      elements,
                     const unsigned int         begin,
                     const unsigned int         end,
                     const bool                 current_configuration)
    {
      // Faces of the hexahedron in deal.II vertex numbering, vertices in
      // cyclic order.
      constexpr unsigned int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                            {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
      double dt = std::numeric_limits<double>::infinity();
      if (model.p_wave_modulus() <= 0)
        return dt;
      for (unsigned int e = begin; e < end; ++e)
        {
          if (elements.states[e].failed)
            continue;
          double x[8][3];
          gather_positions(nodal, elements.nodes[e], current_configuration, x);
          double a[8][3], g[8][3];
          Hexahedron::to_modes(x, a);
          const double V = Hexahedron::volume_gradient(a, g);
          double       max_area = 0;
          for (const auto &f : faces)
            {
              double d1[3], d2[3], n[3] = {0, 0, 0};
              for (unsigned int c = 0; c < 3; ++c)
                {
                  d1[c] = x[f[2]][c] - x[f[0]][c];
                  d2[c] = x[f[3]][c] - x[f[1]][c];
                }
              Hexahedron::cross(d1, d2, 0.5, n);
              max_area = std::max(max_area, std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
            }
          const double rho = elements.density[e] * elements.reference_volume[e] / std::max(V, 1e-300);
          const double c   = std::sqrt(model.p_wave_modulus() / rho);
          dt               = std::min(dt, (V > 0 ? V : 0.) / max_area / c);
        }
      return dt;
    }
  } // namespace Solver
} // namespace IceImpact
