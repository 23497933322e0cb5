#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/solver/node_selector.h>

namespace IceImpact
{
  namespace Solver
  {
    /** Time stepping and erosion settings (subsections "Time", "Erosion"). */
    struct TimeSettings
    {
      double       end_time         = 0.1;
      double       safety_factor    = 0.9;
      double       fixed_time_step  = 0; ///< 0: stable step, re-estimated
      unsigned int update_interval  = 10; ///< steps between stable-step estimates
      bool         subcycling       = false; ///< multi-rate steps per component (solver/subcycling.h)
      unsigned int subcycling_largest_ratio = 4;
      double       subcycling_safety_factor = 0.9; ///< of a subcycled component's own stable step
      unsigned int erosion_interval = 10; ///< steps between removals of failed elements
      unsigned int nonlocal_interval = 1; ///< steps between updates of the non-local failure measures
      bool         repartition      = true; ///< rebalance ranks when elements are removed
      double       repartition_imbalance = 0.1; ///< ... if max/mean elements per rank exceeds 1 + this
      /** Switch departed cells to FE_Nothing once this share of the elements has departed. */
      double       compaction_fraction = 0.1;
      /** |energy balance error| above which the run stops (0: never). */
      double       energy_error_limit = 0.5;
      /** Cells (by centre) that start eroded: a crack or gap through the body. */
      NodeSelector initially_eroded;
      /** Fragments of at most this many elements erode (0: none). */
      unsigned int fragment_size_limit = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Solver
} // namespace IceImpact
