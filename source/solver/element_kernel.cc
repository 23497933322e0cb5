#include <ice_impact/kinematics/objective_rotation.h>
#include <ice_impact/solver/assumed_strain_hourglass.h>
#include <ice_impact/material/crack_band.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/utilities/simd_lanes.h>
#include <ice_impact/solver/hexahedron.h>

#include "hourglass_modulus.h"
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
      using SymmetricLanes::contract;
      using SymmetricLanes::row;
      using HourglassModulus::tangent_scale;
      using TensileDamage::apply_fade;
      using TensileDamage::grown_damage;

      /**
       * Elements handled together: one virtual material call per batch. A
       * multiple of every lane count, and small enough that a batch's
       * scratch (about 17 KB with 8 lanes) stays in the L1 cache: 64
       * elements cost 30 % more per element on the 50 mm sphere.
       */
      constexpr unsigned int batch_size = 32;

      /**
       * Per-lane quantities carried from the kinematic stage to the force
       * stage, for Lanes<Number>::size elements at once.
       */
      template <typename Number>
      struct Scratch
      {
        static constexpr unsigned int lanes = Lanes<Number>::size;

        Number strain_increment[6];
        Number rotated_old_stress[6];
        Number rotated_old_plastic_strain[6];
        Number rotation[3][3];
        Number end_modes[8][3];
        Number hourglass_increment[4][3];
        /** ΔQ_α of this step's Δq_α (global components). */
        Number hourglass_force_increment[4][3];
        Number mid_volume;
        Number bulk_viscosity;
        /** The lane's element; a lane past the range repeats lane 0's (never written). */
        unsigned int element[lanes];
        /** Offsets of the lane's entries in the arrays of states and hourglass forces. */
        unsigned int state_offset[lanes];
        unsigned int hourglass_offset[lanes];
        bool         active[lanes];
        bool         had_released_stress[lanes];
        bool         any_active;
      };

      /**
       * The kernel of compute_internal_forces() for Lanes<Number>::size
       * elements at a time: Number is double (the scalar reference) or
       * SimdLanes (one element per SIMD lane). Every lane does the
       * same arithmetic as the scalar kernel; what differs per element --
       * failure, inversion, the nodes its forces go to -- is decided lane
       * by lane, so elastic, plastic and failing elements share a batch.
       * A batch goes through three stages: the kinematics of each lane
       * group on the mid-step configuration, one material update for the
       * batch, and each group's failure, energies and nodal forces.
       */
      template <typename Number>
      class LaneKernel
      {
      public:
        using Lane                      = Lanes<Number>;
        static constexpr unsigned int W = Lane::size;
        static_assert(batch_size % W == 0, "a batch holds whole lane groups");

        LaneKernel(const Material::Interface &model,
                   const ElementSettings &    settings,
                   const double               dt,
                   const NodalView &          nodal,
                   ElementArrays &            elements,
                   const unsigned int         begin)
          : model(model)
          , settings(settings)
          , dt(dt)
          , nodal(nodal)
          , elements(elements)
          , begin(begin)
          , wave_modulus(model.p_wave_modulus())
          , finite(settings.finite_deformation)
          , assumed_strain(settings.hourglass_control == ElementSettings::HourglassControl::assumed_strain)
          , hourglass_moduli(AssumedStrainHourglass::Moduli::from_lame(model.lame_lambda(), wave_modulus))
          , crack_band(model)
          , nonlocal(model.nonlocal_failure_length() > 0)
          , nonlocal_strain(nonlocal && model.nonlocal_failure_strain())
          , release_flag(model.stress_release_flag())
          , tracks_release(release_flag != dealii::numbers::invalid_unsigned_int)
          , stress_base(&elements.states[begin].stress.access_raw_entry(0))
          , plastic_base(&elements.states[begin].plastic_strain.access_raw_entry(0))
          , hourglass_base(elements.hourglass[begin].data())
        {}

        KernelTotals
        run(const unsigned int end)
        {
          for (unsigned int first = begin; first < end; first += batch_size)
            {
              const unsigned int n = std::min(batch_size, end - first);
              for (unsigned int b0 = 0; b0 < n; b0 += W)
                if (start_group(scratch[b0 / W], first, b0, n))
                  kinematics(scratch[b0 / W], increments + b0);
              update_materials(first, n);
              for (unsigned int b0 = 0; b0 < n; b0 += W)
                if (scratch[b0 / W].any_active)
                  finish(scratch[b0 / W]);
            }
          return totals;
        }

      private:
        /** Lanes b0, b0 + 1, ... of the batch at @p first: their elements, offsets, activity. */
        bool
        start_group(Scratch<Number> &s, const unsigned int first, const unsigned int b0, const unsigned int n)
        {
          s.any_active = false;
          for (unsigned int l = 0; l < W; ++l)
            {
              const bool present    = b0 + l < n;
              s.element[l]          = first + b0 + (present ? l : 0);
              s.state_offset[l]     = (s.element[l] - begin) * state_stride;
              s.hourglass_offset[l] = (s.element[l] - begin) * 12;
              s.active[l]           = present && !elements.states[s.element[l]].failed;
              s.any_active          = s.any_active || s.active[l];
              increments[b0 + l]    = SymmetricTensor<2, 3>();
            }
          return s.any_active;
        }

        /** Stage 1: the group's kinematics on the mid-step configuration. */
        void
        kinematics(Scratch<Number> &s, SymmetricTensor<2, 3> *group_increments)
        {
          Number a_mid[8][3], du_modes[8][3], g[8][3], L[3][3];
          const Number V_mid = velocity_gradient(s, a_mid, du_modes, g, L);
          for (unsigned int k = 0; k < 6; ++k)
            s.strain_increment[k] = 0.5 * (L[row[k]][column[k]] + L[column[k]][row[k]]);
          rotate_old_state(s, L, group_increments);
          hourglass_increments(s, L, a_mid, du_modes, g, 1. / V_mid);
          // End-of-step geometry: modes are linear, a_end = a_mid + ½ Δũ.
          for (unsigned int p = 0; p < 8; ++p)
            for (unsigned int c = 0; c < 3; ++c)
              s.end_modes[p][c] = finite ? a_mid[p][c] + 0.5 * du_modes[p][c] : a_mid[p][c];
          s.bulk_viscosity = settings.bulk_viscosity ? bulk_viscosity(s, g, V_mid) : Number(0.);
        }

        /**
         * The mid-step modes a_mid, the modes of the step's displacement
         * Δũ, the volume gradients g and L = ∂Δu/∂x_mid = (1/V) Σ_p Δũ_p ⊗
         * g_p; returns the mid-step volume. A lane whose element has turned
         * inside out drops out.
         */
        Number
        velocity_gradient(Scratch<Number> &s, Number (&a_mid)[8][3], Number (&du_modes)[8][3], Number (&g)[8][3],
                          Number (&L)[3][3])
        {
          unsigned int node[8][W];
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int l = 0; l < W; ++l)
              node[I][l] = elements.nodes[s.element[l]][I];
          Number du[8][3], x_mid[8][3];
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              {
                const Number X = Lane::gather(nodal.reference_position + c, node[I]);
                du[I][c]       = Lane::gather(nodal.velocity + c, node[I]);
                du[I][c] *= dt;
                x_mid[I][c] = finite ? X + Lane::gather(nodal.displacement + c, node[I]) - 0.5 * du[I][c] : X;
              }

          Hexahedron::to_modes(x_mid, a_mid);
          Hexahedron::to_modes(du, du_modes);
          const Number V_mid = Hexahedron::volume_gradient(a_mid, g);
          s.mid_volume       = V_mid;
          for (unsigned int l = 0; l < W; ++l)
            if (s.active[l] && !(Lane::get(V_mid, l) > 0))
              {
                if (totals.inverted_element < 0)
                  totals.inverted_element = s.element[l];
                s.active[l] = false;
              }

          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              L[i][j] = 0.;
          for (const unsigned int p : Hexahedron::gradient_modes)
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                L[i][j] += du_modes[p][i] * g[p][j];
          const Number inverse_volume = 1. / V_mid;
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              L[i][j] *= inverse_volume;
          return V_mid;
        }

        /**
         * The old stress and plastic strain, rotated with the material
         * (Hughes-Winget), written back to the lanes' states as the start
         * of the model's update, with the strain increments it gets.
         */
        void
        rotate_old_state(Scratch<Number> &s, const Number (&L)[3][3], SymmetricTensor<2, 3> *group_increments)
        {
          Number stress[3][3], plastic_strain[3][3];
          for (unsigned int k = 0; k < 6; ++k)
            {
              stress[row[k]][column[k]] = stress[column[k]][row[k]] = Lane::gather(stress_base + k, s.state_offset);
              plastic_strain[row[k]][column[k]] = plastic_strain[column[k]][row[k]] =
                Lane::gather(plastic_base + k, s.state_offset);
            }
          if (finite)
            {
              Kinematics::cayley_rotation(L, s.rotation);
              Kinematics::rotate_in_place(stress, s.rotation);
              Kinematics::rotate_in_place(plastic_strain, s.rotation);
            }
          else
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                s.rotation[i][j] = (i == j ? 1. : 0.);
          double stress_lanes[6][W], plastic_lanes[6][W], increment_lanes[6][W];
          for (unsigned int k = 0; k < 6; ++k)
            {
              s.rotated_old_stress[k]         = stress[row[k]][column[k]];
              s.rotated_old_plastic_strain[k] = plastic_strain[row[k]][column[k]];
              Lane::store(s.rotated_old_stress[k], stress_lanes[k]);
              Lane::store(s.rotated_old_plastic_strain[k], plastic_lanes[k]);
              Lane::store(s.strain_increment[k], increment_lanes[k]);
            }
          for (unsigned int l = 0; l < W; ++l)
            if (s.active[l])
              {
                const unsigned int    e     = s.element[l];
                Material::PointState &state = elements.states[e];
                for (unsigned int k = 0; k < 6; ++k)
                  {
                    state.stress.access_raw_entry(k)         = stress_lanes[k][l];
                    state.plastic_strain.access_raw_entry(k) = plastic_lanes[k][l];
                    group_increments[l].access_raw_entry(k)  = increment_lanes[k][l];
                  }
                s.had_released_stress[l] = tracks_release && elements.history_row(e)[release_flag] != 0.;
              }
        }

        /**
         * Hourglass increments Δq_α = 8 (Δũ_α - L a_α), orthogonal to every
         * linear field (so they vanish in the patch test), and the elastic
         * force increments ΔQ_α of the chosen control.
         */
        void
        hourglass_increments(Scratch<Number> &s, const Number (&L)[3][3], const Number (&a_mid)[8][3],
                             const Number (&du_modes)[8][3], const Number (&g)[8][3], const Number inverse_volume)
        {
          for (unsigned int m = 0; m < 4; ++m)
            {
              const unsigned int p = Hexahedron::hourglass_modes[m];
              for (unsigned int i = 0; i < 3; ++i)
                s.hourglass_increment[m][i] =
                  8. * (du_modes[p][i] - (L[i][0] * a_mid[p][0] + L[i][1] * a_mid[p][1] + L[i][2] * a_mid[p][2]));
            }
          if (assumed_strain)
            {
              AssumedStrainHourglass::force_increments(a_mid, s.mid_volume, s.hourglass_increment, hourglass_moduli,
                                                       s.hourglass_force_increment);
              return;
            }
          Number gg = 0.;
          for (const unsigned int p : Hexahedron::gradient_modes)
            gg += g[p][0] * g[p][0] + g[p][1] * g[p][1] + g[p][2] * g[p][2];
          const Number stiffness = settings.hourglass_coefficient * wave_modulus * gg * inverse_volume / 64.;
          for (unsigned int m = 0; m < 4; ++m)
            for (unsigned int i = 0; i < 3; ++i)
              s.hourglass_force_increment[m][i] = stiffness * s.hourglass_increment[m][i];
        }

        /** Bulk viscosity from the volumetric strain rate (compression only). */
        Number
        bulk_viscosity(const Scratch<Number> &s, const Number (&g)[8][3], const Number V_mid) const
        {
          const Number rate = (s.strain_increment[0] + s.strain_increment[1] + s.strain_increment[2]) / dt;
          const Number rho  = Lane::gather(elements.density.data(), s.element) *
                             Lane::gather(elements.reference_volume.data(), s.element) / V_mid;
          // Length across the thinnest direction, V / (largest face
          // area), the length of the stable time step: with V^(1/3)
          // a thin element would be damped beyond the limit that
          // the time step allows for (LS-DYNA's Q = C_l c term).
          // For the linear modes p = ξ, η, ζ, |∂V/∂a_p| is twice the
          // area of the mid-section normal to p (exact for a
          // parallelepiped).
          Number largest_section = 0.;
          for (const unsigned int p : {1u, 2u, 4u})
            largest_section = lane_max(largest_section, g[p][0] * g[p][0] + g[p][1] * g[p][1] + g[p][2] * g[p][2]);
          const Number length = 2. * V_mid / lane_sqrt(largest_section);
          const Number c      = lane_sqrt(wave_modulus / rho);
          return lane_select(rate < 0.,
                             rho * length *
                               (settings.bulk_viscosity_quadratic * length * rate * rate -
                                settings.bulk_viscosity_linear * c * rate),
                             Number(0.));
        }

        /** Stage 2: the material update, one call for the batch. */
        void
        update_materials(const unsigned int first, const unsigned int n)
        {
          const auto start = std::chrono::steady_clock::now();
          model.update_stresses(dealii::make_array_view(increments, increments + n),
                                dealii::make_array_view(&elements.states[first], &elements.states[first] + n),
                                elements.history_view(first));
          totals.material_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }

        /** What stage 3 decides per lane before the energies are booked. */
        struct LaneEnd
        {
          Material::FailureMode failure[W];
          /** The element fails now: it exerts no end-of-step force. */
          bool   fails[W];
          double fade_old[W], fade_new[W];
          double fade_dissipation[W] = {};
        };

        /** Stage 3: the group's failure, hourglass forces, energies and nodal forces. */
        void
        finish(Scratch<Number> &s)
        {
          LaneEnd end;
          failure_and_damage(s, end);
          // 0 in a lane whose element fails now, else 1.
          double keep_lanes[W];
          for (unsigned int l = 0; l < W; ++l)
            keep_lanes[l] = end.fails[l] ? 0. : 1.;
          const Number keep = Lane::load(keep_lanes);

          Number stress[6], plastic_strain_change[6], end_stress_sum[6], old_stress[6];
          for (unsigned int k = 0; k < 6; ++k)
            {
              stress[k]                = Lane::gather(stress_base + k, s.state_offset);
              old_stress[k]            = s.rotated_old_stress[k];
              plastic_strain_change[k] = Lane::gather(plastic_base + k, s.state_offset) - s.rotated_old_plastic_strain[k];
            }
          if (std::any_of(end.fade_new, end.fade_new + W, [](const double d) { return d > 0.; }))
            apply_fade<Number>(model, end.fade_old, end.fade_new, s.mid_volume, old_stress, stress,
                               end.fade_dissipation);
          for (unsigned int k = 0; k < 6; ++k)
            end_stress_sum[k] = (s.mid_volume * 0.5) * (old_stress[k] + keep * stress[k]);
          // Trapezoidal work over the step of the stress, the hourglass
          // forces Q_α and the bulk viscosity q: each acted with its old
          // value in the forces at the start of the step and acts with its
          // new value at the end -- except in an element failing now,
          // which exerts no end-of-step force (so only the old values work,
          // consistent with the nodal forces actually applied).
          const Number stress_work = contract(end_stress_sum, s.strain_increment);
          const Number hourglass_scale =
            settings.tangent_hourglass ?
              tangent_scale(s.strain_increment, plastic_strain_change, settings.hourglass_tangent_floor) :
              Number(1.);
          // Q_α ← R Q_α + s k Δq_α (rotated with the material, Hughes-Winget).
          Number Q[4][3];
          Number hourglass_work = 0.;
          for (unsigned int m = 0; m < 4; ++m)
            for (unsigned int i = 0; i < 3; ++i)
              {
                Number rotated = 0.;
                for (unsigned int j = 0; j < 3; ++j)
                  rotated += s.rotation[i][j] * Lane::gather(hourglass_base + 3 * m + j, s.hourglass_offset);
                Q[m][i] = keep * (rotated + hourglass_scale * s.hourglass_force_increment[m][i]);
                hourglass_work += 0.5 * (rotated + Q[m][i]) * s.hourglass_increment[m][i];
              }
          const Number q_new = keep * s.bulk_viscosity;
          const Number bulk_work =
            -0.5 * (Lane::gather(elements.bulk_viscosity.data(), s.element) + q_new) *
            (s.strain_increment[0] + s.strain_increment[1] + s.strain_increment[2]) * s.mid_volume;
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
          const Number plastic_work = s.mid_volume * contract(stress, plastic_strain_change);
          book(s, end, stress_work, hourglass_work, bulk_work, plastic_work, q_new, Q);
          nodal_forces(s, end, stress, Q);
        }

        /**
         * The failure test of each lane's element and the growth of its
         * damage. A non-local criterion reads the averaged measures of the
         * step's start (doc/ice_model.md, "Non-local failure").
         */
        void
        failure_and_damage(const Scratch<Number> &s, LaneEnd &end) const
        {
          for (unsigned int l = 0; l < W; ++l)
            {
              end.failure[l] = !s.active[l] ? Material::FailureMode::none :
                                              TensileDamage::element_failure(model, elements, s.element[l], nonlocal,
                                                                             nonlocal_strain);
              end.fails[l] = end.failure[l] != Material::FailureMode::none;
            }
          for (unsigned int l = 0; l < W; ++l)
            {
              end.fade_old[l] = end.fade_new[l] = s.active[l] ? elements.fade[s.element[l]] : 0.;
              if (s.active[l])
                {
                  end.fade_new[l] = grown_damage(model, crack_band, elements, s.element[l], dt, end.failure[l]);
                  end.fails[l]    = end.failure[l] != Material::FailureMode::none;
                }
            }
        }

        /** The lanes' energies and end-of-step state; an element failing now leaves the balance. */
        void
        book(const Scratch<Number> &s, const LaneEnd &end, const Number stress_work, const Number hourglass_work,
             const Number bulk_work, const Number plastic_work, const Number q_new, const Number (&Q)[4][3])
        {
          double stress_work_lanes[W], hourglass_work_lanes[W], bulk_work_lanes[W], plastic_work_lanes[W],
            q_lanes[W], Q_lanes[4][3][W];
          Lane::store(stress_work, stress_work_lanes);
          Lane::store(hourglass_work, hourglass_work_lanes);
          Lane::store(bulk_work, bulk_work_lanes);
          Lane::store(plastic_work, plastic_work_lanes);
          Lane::store(q_new, q_lanes);
          for (unsigned int m = 0; m < 4; ++m)
            for (unsigned int i = 0; i < 3; ++i)
              Lane::store(Q[m][i], Q_lanes[m][i]);
          for (unsigned int l = 0; l < W; ++l)
            {
              if (!s.active[l])
                continue;
              const unsigned int e = s.element[l];
              elements.internal_energy[e] += stress_work_lanes[l];
              for (unsigned int m = 0; m < 4; ++m)
                for (unsigned int i = 0; i < 3; ++i)
                  elements.hourglass[e][3 * m + i] = Q_lanes[m][i][l];
              elements.bulk_viscosity[e] = q_lanes[l];
              elements.plastic_energy[e] += plastic_work_lanes[l] + end.fade_dissipation[l];
              elements.fade[e] = end.fade_new[l];
              if (tracks_release && elements.history_row(e)[release_flag] != 0. && !s.had_released_stress[l])
                elements.plastic_energy[e] = elements.internal_energy[e];
              elements.hourglass_energy[e] += hourglass_work_lanes[l];
              totals.hourglass_work += hourglass_work_lanes[l];
              totals.bulk_viscosity_work += bulk_work_lanes[l];
              if (end.fails[l])
                fail_element(elements, e, end.failure[l], totals);
            }
        }

        /** Nodal forces of the lanes that still carry stress, on the end-of-step configuration. */
        void
        nodal_forces(const Scratch<Number> &s, const LaneEnd &end, const Number (&stress)[6], const Number (&Q)[4][3])
        {
          Number       g[8][3];
          const Number V = Hexahedron::volume_gradient(s.end_modes, g);
          bool         pushes[W];
          bool         any_pushes = false;
          for (unsigned int l = 0; l < W; ++l)
            {
              pushes[l] = s.active[l] && !end.fails[l];
              if (pushes[l] && !(Lane::get(V, l) > 0))
                {
                  if (totals.inverted_element < 0)
                    totals.inverted_element = s.element[l];
                  pushes[l] = false;
                }
              any_pushes = any_pushes || pushes[l];
            }
          if (!any_pushes)
            return;
          // Stress used for the forces: σ - q I; hourglass part enters as
          // T = Σ_α Q_α ⊗ a_α (F_p = (σ - 8T/V) g_p) plus 8 Q_α on mode α.
          Number S[3][3];
          for (unsigned int k = 0; k < 6; ++k)
            S[row[k]][column[k]] = S[column[k]][row[k]] = stress[k];
          for (unsigned int i = 0; i < 3; ++i)
            S[i][i] -= s.bulk_viscosity;
          const Number hourglass_factor = 8. / V;
          for (unsigned int m = 0; m < 4; ++m)
            {
              const unsigned int p = Hexahedron::hourglass_modes[m];
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = 0; j < 3; ++j)
                  S[i][j] -= hourglass_factor * Q[m][i] * s.end_modes[p][j];
            }
          Number F[8][3];
          for (unsigned int p = 0; p < 8; ++p)
            for (unsigned int i = 0; i < 3; ++i)
              F[p][i] = 0.;
          for (const unsigned int p : Hexahedron::gradient_modes)
            for (unsigned int i = 0; i < 3; ++i)
              F[p][i] = S[i][0] * g[p][0] + S[i][1] * g[p][1] + S[i][2] * g[p][2];
          for (unsigned int m = 0; m < 4; ++m)
            for (unsigned int i = 0; i < 3; ++i)
              F[Hexahedron::hourglass_modes[m]][i] += 8. * Q[m][i];
          Number f[8][3];
          Hexahedron::from_modes(F, f);
          double f_lanes[8][3][W];
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              Lane::store(f[I][c], f_lanes[I][c]);
          // Lane by lane: elements of one group may share nodes.
          for (unsigned int l = 0; l < W; ++l)
            if (pushes[l])
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int c = 0; c < 3; ++c)
                  nodal.force[elements.nodes[s.element[l]][I] + c] -= f_lanes[I][c][l];
        }

        // The element arrays as flat arrays of doubles, for gathers by offset.
        static_assert(sizeof(Material::PointState) % sizeof(double) == 0 &&
                        sizeof(std::array<double, 12>) == 12 * sizeof(double),
                      "element entries are whole doubles");
        static constexpr unsigned int state_stride = sizeof(Material::PointState) / sizeof(double);

        const Material::Interface &model;
        const ElementSettings &    settings;
        const double               dt;
        const NodalView &          nodal;
        ElementArrays &            elements;
        const unsigned int         begin;
        const double               wave_modulus;
        const bool                 finite;
        const bool                 assumed_strain;
        const AssumedStrainHourglass::Moduli hourglass_moduli;
        const Material::CrackBand            crack_band;
        const bool                           nonlocal;
        const bool                           nonlocal_strain;
        /** The model's crack flag, if it has one (a virtual call per range, not per point). */
        const unsigned int  release_flag;
        const bool          tracks_release;
        const double *const stress_base;
        const double *const plastic_base;
        const double *const hourglass_base;

        KernelTotals          totals;
        Scratch<Number>       scratch[batch_size / W];
        SymmetricTensor<2, 3> increments[batch_size];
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
      return settings.vectorized ? LaneKernel<SimdLanes>(model, settings, dt, nodal, elements, begin).run(end) :
                                   LaneKernel<double>(model, settings, dt, nodal, elements, begin).run(end);
    }


  } // namespace Solver
} // namespace IceImpact
