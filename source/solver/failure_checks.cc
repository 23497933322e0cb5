// What the solver says when a run becomes unstable (doc/running.md, "When a
// run fails"): the cause, the step and time, the cell and a remedy.

#include <deal.II/base/mpi.h>

#include <ice_impact/solver/explicit_solver.h>

#include <cmath>
#include <sstream>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    namespace
    {
      std::string
      instability_message(const std::string &cause, const unsigned int step, const double time,
                          const std::string &cell, const std::string &remedy)
      {
        std::ostringstream message;
        message << "the run became unstable in step " << step << " (t = " << time << " s): " << cause;
        if (!cell.empty())
          message << ", in the element of " << cell;
        message << "; " << remedy;
        return message.str();
      }
    } // namespace


    InstabilityError::InstabilityError(const std::string &cause_, const unsigned int step_,
                                       const double time_, const std::string &cell_,
                                       const std::string &remedy)
      : std::runtime_error(instability_message(cause_, step_, time_, cell_, remedy))
      , cause(cause_)
      , step(step_)
      , time(time_)
      , cell(cell_)
    {}


    std::string
    ExplicitSolver::describe_element(const int e) const
    {
      std::string mine;
      if (e >= 0)
        {
          const Part &       part = parts[element_cells[e]->material_id()];
          const Body &       body = bodies[part.body];
          const Point<3>     x    = element_cells[e]->center();
          std::ostringstream text;
          text << "body '" << body.name << "', component '" << body.component_names[part.component]
               << "', reference position (" << x[0] << ", " << x[1] << ", " << x[2] << ") m";
          mine = text.str();
        }
      for (const std::string &text : Utilities::MPI::all_gather(communicator, mine))
        if (!text.empty())
          return text;
      return "";
    }


    void
    ExplicitSolver::check_energy_balance(const EnergyBalance &e) const
    {
      const double error = e.relative_error();
      if (time.energy_error_limit <= 0 || std::abs(error) <= time.energy_error_limit)
        return;
      // Energy created in one place shows as the largest internal energy
      // per unit mass.
      int    worst = -1;
      double most  = 0;
      for (unsigned int i = 0; i < elements.size(); ++i)
        if (!elements.states[i].failed)
          {
            const double specific = std::abs(elements.internal_energy[i] + elements.hourglass_energy[i]) /
                                    (elements.density[i] * elements.reference_volume[i]);
            if (!(specific <= most)) // NaN counts as worst
              worst = i, most = specific;
          }
      const double global_most = Utilities::MPI::max(std::isfinite(most) ? most : 1e300, communicator);
      const bool   mine        = worst >= 0 && (std::isfinite(most) ? most : 1e300) == global_most;
      std::ostringstream cause;
      if (std::isfinite(error))
        cause << "the energy balance error reached " << 100 * error << " % (limit "
              << 100 * time.energy_error_limit << " %: energy is being created)";
      else
        cause << "the energy account became NaN or infinite";
      std::string cell = describe_element(mine ? worst : -1);
      if (!cell.empty())
        cell += " (the largest internal energy per unit mass)";
      throw InstabilityError(cause.str(), step_number, current_time, cell,
                             "reduce 'Time/Safety factor', check the contact penalty "
                             "('Contact/Penalty scale') and material parameters");
    }
  } // namespace Solver
} // namespace IceImpact
