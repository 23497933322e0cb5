#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/solver/body.h>

#include <string>
#include <vector>

namespace IceImpact
{
  namespace Collision
  {
    /**
     * 'Output/Probes': nodes whose mean displacement and velocity the time
     * history reports (doc/running.md, "Probes"), as a comma-separated list
     * of 'name: body: nodes', where nodes is 'nearest x y z' (the body's node
     * nearest that reference point) or a node selection ('boundary 4',
     * 'box ...; plane z 0', ...).
     */
    struct ProbeSettings
    {
      /** Per body, in the order of @p body_names at parse time. */
      std::vector<std::vector<Solver::Probe>> probes;

      /** Declare in the current subsection ('Output'). */
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::vector<std::string> &body_names);
    };
  } // namespace Collision
} // namespace IceImpact
