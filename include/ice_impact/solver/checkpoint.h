#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/solver/explicit_solver.h>

#include <cstdint>
#include <string>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * When to write checkpoints (subsection "Checkpoint", doc/running.md,
     * "Checkpoint and restart"): every so many steps or wall-clock seconds.
     */
    struct CheckpointSettings
    {
      enum class Unit
      {
        off,
        steps,
        wall_seconds
      };
      Unit   unit     = Unit::wall_seconds;
      double interval = 1800; ///< steps or wall seconds

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * Write a checkpoint of @p solver with @p caller_state into
     * <@p output_directory>/checkpoint, atomically (collective): everything
     * goes to checkpoint.tmp/, is synced to disk, and only then replaces
     * the previous checkpoint (kept as checkpoint.old until the rename has
     * succeeded). A kill at any moment leaves a complete checkpoint or
     * checkpoint.old. Returns the bytes written.
     */
    std::uintmax_t
    write_checkpoint(ExplicitSolver &solver, const std::string &output_directory,
                     const std::string &caller_state);

    /**
     * The folder of the newest complete checkpoint in @p output_directory
     * (checkpoint/, else checkpoint.old/), or empty if there is none.
     */
    std::string
    find_checkpoint(const std::string &output_directory);
  } // namespace Solver
} // namespace IceImpact
