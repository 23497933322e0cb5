#pragma once

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Collision
  {
    /**
     * The progress line's pace and ETA from the run's recent progress
     * rather than its average since the start (doc/running.md, "What a
     * run writes"). A collision run slows as it goes: the ice's step shrinks
     * as it crushes, contact and erosion add work, and a run that shares
     * the machine for a while runs slower for that while. The average over
     * the whole session lags every such change: a run that halves its pace
     * half-way reports an ETA a third short.
     *
     * Here the pace (wall seconds per simulated second) is the ratio of two
     * sums over the progress samples, the wall time W = Σ d_i Δwall_i and
     * the simulated time S = Σ d_i Δt_i, each sample's weight d_i decaying
     * as exp(-(wall time since it) / memory); the step rate is the steps'
     * sum over W. The memory is a tenth of the session's wall time so far,
     * but at least one minute: long enough to average out the step-to-step
     * noise of erosion and output, short enough to follow a change within a
     * tenth of the run. A ratio of sums weights each sample by its own
     * length, so a short, slow sample (a first step with the first contact
     * search and snapshot, seconds for microseconds of simulated time)
     * counts for its seconds only; a mean of the samples' paces would start
     * from that one sample's pace, thousands of times too slow, and take
     * many memories to forget it.
     */
    class RemainingTime
    {
    public:
      /**
       * A sample at @p wall seconds since the session started, at
       * simulated time @p time and step @p step; the first sample is the
       * session's start.
       */
      void
      add(const double wall, const double time, const double step)
      {
        if (started && wall > last_wall && time > last_time)
          {
            const double span  = wall - last_wall;
            const double decay = std::exp(-span / std::max(minimum_memory, memory_fraction * wall));
            wall_sum           = decay * wall_sum + span;
            time_sum           = decay * time_sum + (time - last_time);
            step_sum           = decay * step_sum + (step - last_step);
          }
        started   = true;
        last_wall = wall;
        last_time = time;
        last_step = step;
      }

      /** Wall seconds left to reach @p end_time at the recent pace (0 before two samples). */
      double
      seconds_left(const double end_time) const
      {
        return time_sum > 0 ? wall_sum / time_sum * std::max(0., end_time - last_time) : 0.;
      }

      /** Steps per wall second, recently (0 before two samples). */
      double
      steps_per_second() const
      {
        return wall_sum > 0 ? step_sum / wall_sum : 0.;
      }

      /** The memory of the sums as a fraction of the wall time so far, and its floor [s]. */
      static constexpr double memory_fraction = 0.1, minimum_memory = 60;

    private:
      bool   started   = false;
      double last_wall = 0, last_time = 0, last_step = 0;
      /** The decayed sums of the samples' wall time, simulated time and steps. */
      double wall_sum = 0, time_sum = 0, step_sum = 0;
    };
  } // namespace Collision
} // namespace IceImpact
