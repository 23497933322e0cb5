#pragma once

// A run's time history sampled every 5th step, with a checkpoint on the way
// (the restart tests: restart_reproduces, restart_hull_collision).

#include <ice_impact/solver/checkpoint.h>

#include <string>
#include <vector>

#include "eroding_sphere.h"

namespace testing
{
  using History = std::vector<std::vector<double>>;

  /**
   * Advance @p solver to @p last_step, a time_history_row() every 5th step;
   * at @p checkpoint_step a checkpoint into @p checkpoint_folder with
   * @p caller_state, if a folder is given.
   */
  inline History
  sampled_history(Solver::ExplicitSolver &solver, const unsigned int last_step,
                  const unsigned int checkpoint_step = 0, const std::string &checkpoint_folder = "",
                  const std::string &caller_state = "")
  {
    History h;
    while (solver.get_step() < last_step)
      {
        solver.advance();
        if (solver.get_step() % 5 == 0)
          h.push_back(time_history_row(solver));
        if (solver.get_step() == checkpoint_step && !checkpoint_folder.empty())
          Solver::write_checkpoint(solver, checkpoint_folder, caller_state);
      }
    return h;
  }
} // namespace testing
