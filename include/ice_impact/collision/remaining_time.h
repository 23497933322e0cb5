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
     * half-way reports an ETA a third short. Here the pace (wall seconds
     * per simulated second) and the step rate are exponential means over
     * the progress samples, with a memory of a tenth of the session's wall
     * time so far, but at least one minute: long enough to average out the
     * step-to-step noise of erosion and output, short enough to follow a
     * change within a tenth of the run.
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
        if (samples > 0 && wall > last_wall && time > last_time)
          {
            const double span = wall - last_wall;
            const double w    = 1 - std::exp(-span / std::max(minimum_memory, memory_fraction * wall));
            const double pace = span / (time - last_time);
            const double rate = (step - last_step) / span;
            mean_pace         = samples == 1 ? pace : mean_pace + w * (pace - mean_pace);
            mean_rate         = samples == 1 ? rate : mean_rate + w * (rate - mean_rate);
            ++samples;
          }
        else if (samples == 0)
          samples = 1;
        last_wall = wall;
        last_time = time;
        last_step = step;
      }

      /** Wall seconds left to reach @p end_time at the recent pace (0 before two samples). */
      double
      seconds_left(const double end_time) const
      {
        return samples > 1 ? mean_pace * std::max(0., end_time - last_time) : 0.;
      }

      /** Steps per wall second, recently (0 before two samples). */
      double
      steps_per_second() const
      {
        return samples > 1 ? mean_rate : 0.;
      }

      /** The memory of the means as a fraction of the wall time so far, and its floor [s]. */
      static constexpr double memory_fraction = 0.1, minimum_memory = 60;

    private:
      unsigned int samples   = 0;
      double       last_wall = 0, last_time = 0, last_step = 0;
      double       mean_pace = 0, mean_rate = 0;
    };
  } // namespace Collision
} // namespace IceImpact
