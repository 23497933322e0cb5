// ExplicitSolver's time step: the stages of advance() (doc/formulation.md,
// "Time integration"), the stable step, surface pressure, damping and
// prescribed velocities.

#include <deal.II/base/mpi.h>

#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/solver/solid_shell_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    namespace
    {
      using Clock = std::chrono::steady_clock;
      double
      seconds_since(const Clock::time_point &start)
      {
        return std::chrono::duration<double>(Clock::now() - start).count();
      }

      /** Adds the wall time of its scope to one of the Timings. */
      class AddElapsed
      {
      public:
        explicit AddElapsed(double &total)
          : total(total)
          , start(Clock::now())
        {}
        ~AddElapsed()
        {
          total += seconds_since(start);
        }
        AddElapsed(const AddElapsed &) = delete;
        AddElapsed &
        operator=(const AddElapsed &) = delete;

      private:
        double &          total;
        Clock::time_point start;
      };

      /**
       * Add the body force m_i g of each node's body to the owned entries of
       * @p force (@p nodes: component 0 of the owned nodes) and return
       * its work over the step that led to u^{n+1}, trapezoidal as every
       * other work term (doc/formulation.md, "Gravity"):
       * ½ (f^n + f^{n+1})·Δt v^{n+½} with f constant, except in the first
       * step, which starts from f^0 = 0 (v^{½} = v^0, see setup()).
       */
      double
      add_gravity(const std::vector<Body> &        bodies,
                  const std::vector<unsigned int> &nodes,
                  const std::vector<unsigned int> &node_bodies,
                  const VectorType &               mass,
                  const VectorType &               velocity,
                  const double                     time_step,
                  const bool                       first_step,
                  VectorType &                     force)
      {
        if (std::all_of(bodies.begin(), bodies.end(), [](const Body &b) {
              return b.boundary_conditions.gravity.norm_square() == 0;
            }))
          return 0; // no pass over the nodes where nothing is loaded
        double power = 0;
        for (unsigned int k = 0; k < nodes.size(); ++k)
          {
            const Tensor<1, 3> &g = bodies[node_bodies[k]].boundary_conditions.gravity;
            for (unsigned int c = 0; c < 3; ++c)
              {
                const unsigned int i = nodes[k] + c;
                const double       f = mass.local_element(i) * g[c];
                force.local_element(i) += f;
                power += f * velocity.local_element(i);
              }
          }
        return (first_step ? 0.5 : 1.) * time_step * power;
      }
    } // namespace


    void
    ExplicitSolver::average_failure_measures()
    {
      for (const NonlocalAverage::Range &r : nonlocal_average.averaged_ranges())
        {
          const Material::Interface &model = *bodies[r.body].material;
          for (unsigned int e = r.begin; e < r.end; ++e)
            {
              // The pressure the element acts with: a fading element's
              // released tension is gone (element_kernel.cc, apply_fade).
              const Material::PointState &state = elements.states[e];
              const double                p     = Material::pressure(state.stress);
              const double                d     = elements.fade[e];
              elements.nonlocal_pressure[e]     = (1. - d) * p + d * std::max(p, 0.);
              if (r.strain)
                elements.nonlocal_strain[e] =
                  model.failure_strain_measure(state) * elements.failure_strain_scale[e];
            }
        }
      nonlocal_average.average(elements);
    }


    double
    ExplicitSolver::estimate_stable_time_step() const
    {
      const NodalView view{nodal.reference_position.begin(), nodal.displacement.begin(), nodal.velocity.begin(),
                           nullptr};
      const double local = element_sets.stable_time_step(element_settings, view, elements);
      double stable = Utilities::MPI::min(local, communicator) * time.safety_factor;
      // Every element eroded: nothing limits the step any more.
      if (std::isinf(stable) && dt > 0 && n_active_elements() == 0)
        return dt;
      if (element_settings.bulk_viscosity)
        {
          // LS-DYNA: Δt = l / (Q + sqrt(Q² + c²)) with Q = C_l c from the
          // linear bulk viscosity term.
          const double q = element_settings.bulk_viscosity_linear;
          stable /= q + std::sqrt(1 + q * q);
        }
      if (!(std::isfinite(stable) && stable > 0))
        throw InstabilityError("no finite stable time step (no deformable element left, or one "
                               "is inverted)",
                               step_number + 1, current_time, "",
                               "reduce 'Time/Safety factor' or raise the hourglass coefficient");
      return stable;
    }


    double
    ExplicitSolver::apply_prescribed_velocities(const double dt_mean, const double previous_step, double &kinetic)
    {
      // Called after the free update v = v^{n+½} + Δt_mean f/m. The reaction
      // R^{n+1} = m (v_prescribed - v^{n+½}) / Δt_mean - f^{n+1}
      //         = m (v_prescribed - v_free) / Δt_mean
      // does the work ½ (R^n + R^{n+1}) · Δu^{n+½} over the step, and the
      // kinetic energy product (see advance()) is corrected for the override.
      double work = 0;
      for (const auto &[i, value] : prescribed)
        {
          const double m      = nodal.mass.local_element(i);
          const double v_free = nodal.velocity.local_element(i);
          if (previous_step > 0)
            {
              const double v_old = v_free - dt_mean * nodal.force.local_element(i) / m;
              const double R     = m * (value - v_free) / dt_mean;
              work += 0.5 * (nodal.reaction.local_element(i) + R) * v_old * previous_step;
              kinetic += 0.5 * m * v_old * (value - v_free);
              nodal.reaction.local_element(i) = R;
            }
          nodal.velocity.local_element(i) = value;
        }
      return work;
    }


    void
    ExplicitSolver::advance()
    {
      // The central-difference scheme of doc/formulation.md, "Time
      // integration", one stage per line.
      const double t_new = current_time + dt;
      update_displacements();
      const KernelTotals totals = compute_element_forces(t_new);
      if (Utilities::MPI::max(totals.inverted_element, communicator) >= 0)
        throw InstabilityError("an element turned inside out (negative volume)", step_number + 1,
                               t_new, describe_element(totals.inverted_element),
                               "reduce 'Time/Safety factor' or raise 'Element/Hourglass "
                               "coefficient'");
      const Contact::Step step{t_new, dt};
      const double        rigid_partner_work = add_contact_forces(step);
      energy.book_external_work(
        add_gravity(bodies, owned_nodes, owned_node_bodies, nodal.mass, nodal.velocity, dt, step_number == 0,
                    nodal.force));
      const double dt_new = next_time_step();
      update_velocities(step, dt_new, rigid_partner_work);

      energy.book_element_step(totals);
      erosion.book_element_step(totals);
      current_time = t_new;
      dt           = dt_new;
      ++step_number;
      if (erosion.removal_due(communicator))
        {
          const AddElapsed timer(timings.erosion);
          remove_failed_elements();
        }
    }


    void
    ExplicitSolver::update_displacements()
    {
      const AddElapsed timer(timings.update);
      nodal.update_displacements(dt);
    }


    KernelTotals
    ExplicitSolver::compute_element_forces(const double t_new)
    {
      KernelTotals    totals;
      const NodalView view = nodal.view();
      const auto compute = [&](const bool boundary) {
        const AddElapsed timer(timings.internal_force);
        element_sets.add_internal_forces(boundary, element_settings, dt, view, elements, totals, energy);
      };
      {
        const AddElapsed timer(timings.internal_force);
        nodal.zero_forces();
      }
      if (!nonlocal_average.empty() && step_number % time.nonlocal_interval == 0)
        {
          const AddElapsed timer(timings.internal_force);
          average_failure_measures();
        }
      // The ghost entries' forces travel to their owners while the
      // interior elements, which write owned entries only, are computed.
      compute(true);
      // Surface pressure, also on ghost entries: with the boundary
      // elements' forces, before they travel.
      if (!pressure_faces.empty())
        {
          const AddElapsed timer(timings.internal_force);
          energy.book_external_work(add_pressure_forces(t_new, dt));
        }
      {
        const AddElapsed timer(timings.communication);
        nodal.start_force_exchange();
      }
      compute(false);
      {
        const AddElapsed timer(timings.communication);
        nodal.finish_force_exchange();
      }
      local_element_cycles += elements.size();
      timings.material += totals.material_seconds;
      return totals;
    }


    double
    ExplicitSolver::add_contact_forces(const Contact::Step &step)
    {
      // Penalty contact forces at u^{n+1}, interface by interface.
      const AddElapsed timer(timings.contact);
      double           rigid_partner_work = 0;
      for (unsigned int k = 0; k < interfaces.size(); ++k)
        {
          const auto totals = interfaces[k]->compute_forces(step, interface_histories[k], nodal.force);
          energy.book_interface_work(k, totals.contact_work);
          rigid_partner_work += totals.plate_work;
        }
      return rigid_partner_work;
    }


    double
    ExplicitSolver::next_time_step()
    {
      if (time.fixed_time_step > 0 || ++steps_since_dt_update < time.update_interval)
        return dt;
      steps_since_dt_update = 0;
      return std::min(estimate_stable_time_step(), 1.05 * dt);
    }


    void
    ExplicitSolver::update_velocities(const Contact::Step &step, const double dt_new, double rigid_partner_work)
    {
      // v^{n+3/2} = v^{n+½} + Δt_mean M⁻¹ f^{n+1}.
      const double dt_mean    = 0.5 * (dt + dt_new);
      int          not_finite = -1; ///< an owned entry that became NaN or infinite
      double       kinetic    = 0;  ///< ½ Σ m v^{n+½}·v^{n+3/2}, the kinetic energy of the integer step
      {
        const AddElapsed timer(timings.update);
        if (!damping_rate.empty())
          add_mass_damping();
        if (!mass_scaling.empty())
          mass_scaling.effective_force(nodal.force, nodal.velocity, dt_mean);
        // Only a step that may remove eroded elements needs v^{n+½} after the update.
        if (erosion.removal_step_next())
          velocity_before_update.assign(nodal.velocity.begin(),
                                        nodal.velocity.begin() + nodal.velocity.locally_owned_size());
        kinetic = nodal.update_velocities(dt_mean, not_finite);
      }
      {
        // Constraint contact acts on the updated velocities.
        const AddElapsed timer(timings.contact);
        for (unsigned int k = 0; k < interfaces.size(); ++k)
          {
            double     correction = 0;
            const auto totals     = interfaces[k]->correct_velocities(step, dt_new, dt_mean, nodal.force, nodal.velocity,
                                                                  interface_histories[k], correction);
            kinetic += correction;
            energy.book_interface_work(k, totals.contact_work);
            rigid_partner_work += totals.plate_work;
          }
      }
      double reaction_work = 0;
      {
        const AddElapsed timer(timings.update);
        reaction_work = apply_prescribed_velocities(dt_mean, dt, kinetic);
      }
      throw_if_not_finite(not_finite, step.time);
      {
        const AddElapsed timer(timings.communication);
        nodal.exchange_velocities();
      }
      const AddElapsed timer(timings.update);
      energy.set_kinetic_product(kinetic + mass_scaling.kinetic_product(nodal.velocity));
      energy.book_external_work(reaction_work + rigid_partner_work);
    }


    void
    ExplicitSolver::throw_if_not_finite(const int not_finite, const double t_new) const
    {
      if (Utilities::MPI::max(not_finite, communicator) < 0)
        return;
      // Name an element at the node: the first that holds it.
      int at = -1;
      for (unsigned int e = 0; e < elements.size() && not_finite >= 0 && at < 0; ++e)
        for (const unsigned int node : elements.nodes[e])
          if (static_cast<int>(node) <= not_finite && not_finite < static_cast<int>(node) + 3)
            at = e;
      throw InstabilityError("the velocity became NaN or infinite", step_number + 1, t_new, describe_element(at),
                             "check the material parameters and initial velocities, or "
                             "reduce 'Time/Safety factor'");
    }


    Tensor<1, 3>
    ExplicitSolver::pressure_face_force(const PressureFace &face, const double time) const
    {
      Function<3> &function = *bodies[face.body].boundary_conditions.pressure;
      function.set_time(time);
      const double p = function.value(face.center);
      Point<3>     x[4];
      for (unsigned int a = 0; a < 4; ++a)
        for (unsigned int c = 0; c < 3; ++c)
          x[a][c] = nodal.reference_position.local_element(face.nodes[a] + c) +
                    nodal.displacement.local_element(face.nodes[a] + c);
      return -0.125 * p * cross_product_3d(x[2] - x[0], x[3] - x[1]);
    }


    double
    ExplicitSolver::add_pressure_forces(const double time, const double time_step)
    {
      // A follower load: p(X_c, t) on the current area vector of the face,
      // ½ (x_3 − x_1) × (x_4 − x_2), the exact ∫ n dA of a bilinear face,
      // a quarter to each node (exact for a parallelogram under uniform p).
      // Its work is trapezoidal, ½ (F^n + F^{n+1})·Δu^{n+½} over the
      // face's nodes, as every other force's (doc/formulation.md, "Pressure
      // and mass damping").
      double work = 0;
      for (PressureFace &face : pressure_faces)
        {
          const Tensor<1, 3> F = pressure_face_force(face, time);
          for (unsigned int a = 0; a < 4; ++a)
            for (unsigned int c = 0; c < 3; ++c)
              {
                nodal.force.local_element(face.nodes[a] + c) += F[c];
                work += 0.5 * (face.force[c] + F[c]) * time_step * nodal.velocity.local_element(face.nodes[a] + c);
              }
          face.force = F;
        }
      return work;
    }


    void
    ExplicitSolver::add_mass_damping()
    {
      // f = -α m v^{n+½} at step n+1, booked as dissipation with the
      // trapezoidal work ½ (f^n + f^{n+1})·Δt v^{n+½} (doc/formulation.md,
      // "Pressure and mass damping").
      for (unsigned int i = 0; i < damping_rate.size(); ++i)
        if (damping_rate[i] > 0)
          {
            const double v = nodal.velocity.local_element(i);
            const double f = -damping_rate[i] * nodal.mass.local_element(i) * v;
            energy.book_damping(-(0.5 * (nodal.damping_force.local_element(i) + f) * dt * v));
            nodal.damping_force.local_element(i) = f;
            nodal.force.local_element(i) += f;
          }
    }
  } // namespace Solver
} // namespace IceImpact
