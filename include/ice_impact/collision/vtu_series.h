#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/solver/vtu_selection.h>

#include <string>
#include <utility>
#include <vector>

namespace IceImpact
{
  namespace Collision
  {
    /**
     * A series of VTU snapshots with its own fields, bodies and interval,
     * listed in '<name>.pvd' (doc/running.md, "VTU fields and series"):
     * 'solution' from 'Output/VTU interval', 'VTU fields' and 'VTU
     * bodies', and any of 'Output/Additional VTU series'.
     */
    struct VtuSeries
    {
      std::string          name;
      double               interval = 0; ///< simulated seconds; 0: first and last state only
      Solver::VtuSelection selection;

      /** Where the series stands; kept with each checkpoint. */
      struct State
      {
        unsigned int                                 counter = 0;
        double                                       next    = 0;
        std::vector<std::pair<double, std::string>> snapshots; ///< (time, .pvtu) of the .pvd
      };

      /**
       * Write a snapshot of @p solver into @p directory named @p basename
       * (the series' name, or e.g. 'failed_state') and list it in
       * '<name>.pvd' (collective; rank 0 writes the record).
       */
      void
      write(const Solver::ExplicitSolver &solver, const std::string &directory, const std::string &basename,
            State &state) const;

      /** Rewrite '<name>.pvd' from @p state (on resume; rank 0). */
      void
      write_record(const std::string &directory, const State &state) const;

      /** Declare the entries in the current subsection ('Output'). */
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /**
       * Parse the series: 'solution' first. Field names are checked against
       * VtuSelection::field_names() and @p history_names (the models' own),
       * bodies against @p body_names.
       */
      static std::vector<VtuSeries>
      parse_parameters(dealii::ParameterHandler &       prm,
                       const double                     vtu_interval,
                       const std::vector<std::string> &body_names,
                       const std::vector<std::string> &history_names);
    };
  } // namespace Collision
} // namespace IceImpact
