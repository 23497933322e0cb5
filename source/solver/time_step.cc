// ExplicitSolver's time step: the stages of advance() (doc/formulation.md,
// "Time integration") and the stable step.

#include <deal.II/base/array_view.h>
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
    ExplicitSolver::estimate_stable_time_step(std::vector<double> *part_steps) const
    {
      const NodalView view{nodal.reference_position.begin(), nodal.displacement.begin(), nodal.velocity.begin(),
                           nullptr};
      // LS-DYNA: Δt = l / (Q + sqrt(Q² + c²)) with Q = C_l c from the
      // linear bulk viscosity term.
      const double q      = element_settings.bulk_viscosity_linear;
      const double factor =
        time.subcycling_safety_factor / (element_settings.bulk_viscosity ? q + std::sqrt(1 + q * q) : 1.);
      double       stable = 0;
      if (part_steps && subcycling.enabled())
        {
          const std::vector<double> local =
            element_sets.stable_time_steps(parts.size(), element_settings, view, elements);
          part_steps->resize(local.size());
          Utilities::MPI::min(make_array_view(local), communicator, make_array_view(*part_steps));
          stable      = *std::min_element(part_steps->begin(), part_steps->end()) * time.safety_factor;
          for (double &s : *part_steps)
            s *= factor;
        }
      else
        stable = Utilities::MPI::min(element_sets.stable_time_step(element_settings, view, elements), communicator) *
                 time.safety_factor;
      // Every element eroded: nothing limits the step any more.
      if (std::isinf(stable) && dt > 0 && n_active_elements() == 0)
        return dt;
      if (element_settings.bulk_viscosity)
        stable /= q + std::sqrt(1 + q * q);
      if (!(std::isfinite(stable) && stable > 0))
        throw InstabilityError("no finite stable time step (no deformable element left, or one "
                               "is inverted)",
                               step_number + 1, current_time, "",
                               "reduce 'Time/Safety factor' or raise the hourglass coefficient");
      return stable;
    }


    void
    ExplicitSolver::advance()
    {
      // The central-difference scheme of doc/formulation.md, "Time
      // integration", one stage per line.
      const double t_new = current_time + dt;
      subcycling.begin_step(dt);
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
        NodalLoads::add_gravity(bodies, node_sets.owned, node_sets.owned_body, nodal, dt, step_number == 0));
      const double dt_new = next_time_step();
      update_velocities(step, dt_new, rigid_partner_work);
      subcycling.end_step(step_number, nodal.displacement);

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
        element_sets.add_internal_forces(boundary, subcycling, 1, element_settings, dt, view, elements, totals,
                                         energy);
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
      {
        const AddElapsed timer(timings.internal_force);
        energy.book_external_work(loads.add_pressure_forces(bodies, nodal, t_new, dt));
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
      if (subcycling.enabled())
        {
          const AddElapsed   timer(timings.internal_force);
          const unsigned int slow = add_subcycled_forces(totals);
          unsigned int       every_step = 0;
          for (const ElementSet &set : element_sets)
            if (subcycling.rate(set.part, set.junction) == 1)
              every_step += set.end - set.begin;
          local_element_cycles += every_step + slow;
        }
      else
        local_element_cycles += elements.size();
      timings.material += totals.material_seconds;
      return totals;
    }


    unsigned int
    ExplicitSolver::add_subcycled_forces(KernelTotals &totals)
    {
      // Each rate's elements see their nodes' mean velocity over their
      // interval T and give the impulse T f at its end (solver/subcycling.h).
      unsigned int computed = 0;
      for (unsigned int rate = subcycling.largest_rate(); rate >= 2; rate /= 2)
        if (subcycling.updated(rate, step_number))
        {
          const NodalView view = subcycling.view(rate, nodal.reference_position, nodal.displacement);
          for (const bool boundary : {true, false})
            element_sets.add_internal_forces(boundary, subcycling, rate, element_settings, subcycling.interval(rate),
                                             view, elements, totals, energy);
          subcycling.add_impulse(rate, dt, nodal.force);
          for (const ElementSet &set : element_sets)
            if (subcycling.rate(set.part, set.junction) == rate)
              computed += set.end - set.begin;
        }
      return computed;
    }


    double
    ExplicitSolver::add_contact_forces(const Contact::Step &step)
    {
      // Penalty contact forces at u^{n+1}, interface by interface.
      const AddElapsed timer(timings.contact);
      double           rigid_partner_work = 0;
      contacts.add_forces(step, nodal.force, energy, rigid_partner_work);
      return rigid_partner_work;
    }


    double
    ExplicitSolver::next_time_step()
    {
      if (time.fixed_time_step > 0 || ++steps_since_dt_update < time.update_interval)
        return dt;
      // A subcycled interval that ends now took its impulse for Δt_mean = Δt:
      // the estimate waits for the next step.
      if (!subcycling.time_step_may_change(step_number))
        return dt;
      steps_since_dt_update = 0;
      std::vector<double> part_steps;
      const double        dt_new = std::min(estimate_stable_time_step(&part_steps), 1.05 * dt);
      subcycling.plan_rates(part_steps, dt_new, false);
      return dt_new;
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
        loads.add_mass_damping(nodal, dt, energy);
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
        contacts.correct_velocities(step, dt_new, dt_mean, nodal, energy, kinetic, rigid_partner_work);
      }
      double reaction_work = 0;
      {
        const AddElapsed timer(timings.update);
        reaction_work = loads.apply_prescribed_velocities(nodal, dt_mean, dt, kinetic);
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


  } // namespace Solver
} // namespace IceImpact
