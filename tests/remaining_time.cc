// The progress line's ETA (include/ice_impact/collision/remaining_time.h)
// against runs whose remaining wall time is known exactly:
// - a constant pace: the ETA is (end - t) times the pace, exactly, and the
//   step rate is the steps' rate;
// - a run whose pace halves half-way (wall seconds per simulated second
//   from 1000 to 2000 at t = 0.5 of 1 s): at t = 0.75, after several
//   memories, the ETA is within 1 % of the new pace's, where the average
//   since the start reads a third short;
// - a run that keeps slowing (its pace growing linearly from 1000 to 2000
//   over the run, as erosion adds work): the ETA at t = 0.75 is within
//   12 % of the time it then takes, where the average since the start
//   reads 27 % short. (An estimate from the recent pace cannot see the
//   slowing still to come: it reads about 10 % short here.)
// - a run whose first step is slow (1.5 s of wall time for 10 µs of
//   simulated time: the first contact search and output), then keeps a
//   constant pace: one minute later the ETA is within 2 % of the pace's,
//   where a mean of the samples' paces, started from the first one's
//   (150 000 s/s), still read 55 times too long (as the progress lines
//   of a 50 000-element run did).
// Progress samples every 5 s of wall time, as `Progress interval` does.

#include <ice_impact/collision/remaining_time.h>

#include <functional>
#include <string>

#include "tests.h"

using IceImpact::Collision::RemainingTime;
using testing::check;
using testing::fmt;

namespace
{
  /**
   * Sample a run of pace @p pace(t) (wall seconds per simulated second) from
   * t = 0 every 5 s of wall time up to simulated time @p until; the
   * estimator and the wall time at the last sample.
   */
  std::pair<RemainingTime, double>
  sampled(const std::function<double(double)> &pace, const double until, double &t)
  {
    RemainingTime estimate;
    double        wall = 0;
    t                  = 0;
    estimate.add(0, 0, 0);
    while (t < until)
      {
        // 5 s of wall time at the pace of the moment, in small pieces.
        for (unsigned int k = 0; k < 100; ++k)
          t += 0.05 / pace(t);
        wall += 5;
        estimate.add(wall, t, 1000 * t);
      }
    return {estimate, wall};
  }

  /** The wall time from @p t to @p end at pace @p pace(t), by the midpoint rule. */
  double
  wall_to_end(const std::function<double(double)> &pace, const double t, const double end)
  {
    const unsigned int n = 100000;
    double             sum = 0;
    for (unsigned int k = 0; k < n; ++k)
      sum += pace(t + (k + 0.5) * (end - t) / n) * (end - t) / n;
    return sum;
  }

  /** At t = 0.75 of a run of pace @p pace, the ETA against the exact remaining time within @p tolerance. */
  void
  check_against_exact(const std::string &what, const std::function<double(double)> &pace, const double tolerance)
  {
    double     t;
    const auto [estimate, wall] = sampled(pace, 0.75, t);
    const double exact = wall_to_end(pace, t, 1), session_average = wall / t * (1 - t);
    check(testing::relatively_close(estimate.seconds_left(1), exact, tolerance),
          what + ", at t = " + fmt(t, 3) + ": ETA " + fmt(estimate.seconds_left(1), 4) + " s, exact " +
            fmt(exact, 4) + " s (within " + fmt(100 * tolerance, 2) + "%); the session average " +
            fmt(session_average, 4) + " s");
  }
} // namespace

int
main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  {
    const auto constant = [](double) { return 100.; };
    double     t;
    const auto [estimate, wall] = sampled(constant, 0.5, t);
    check(testing::relatively_close(estimate.seconds_left(1), 100 * (1 - t), 1e-9),
          "constant pace: ETA " + fmt(estimate.seconds_left(1), 6) + " s, exact " + fmt(100 * (1 - t), 6) + " s");
    check(testing::relatively_close(estimate.steps_per_second(), 10, 1e-9),
          "constant pace: " + fmt(estimate.steps_per_second(), 6) + " steps/s, exact 10");
  }
  check_against_exact("pace halved at t = 0.5", [](const double t) { return t < 0.5 ? 1000. : 2000.; }, 0.01);
  check_against_exact("pace growing with t", [](const double t) { return 1000. * (1 + t); }, 0.12);
  {
    RemainingTime estimate;
    estimate.add(0, 0, 0);
    estimate.add(1.5, 1e-5, 1);
    double wall = 1.5, t = 1e-5;
    for (unsigned int k = 0; k < 12; ++k)
      {
        wall += 5;
        t += 5. / 1000;
        estimate.add(wall, t, 1 + 1e5 * (t - 1e-5));
      }
    check(testing::relatively_close(estimate.seconds_left(1), 1000 * (1 - t), 0.02),
          "a slow first step, one minute on: ETA " + fmt(estimate.seconds_left(1), 4) + " s, exact " +
            fmt(1000 * (1 - t), 4) + " s (within 2%); the session average " + fmt(wall / t * (1 - t), 4) + " s");
    check(testing::relatively_close(estimate.steps_per_second(), 100, 0.02),
          "a slow first step, one minute on: " + fmt(estimate.steps_per_second(), 4) + " steps/s, exact 100");
  }
  const int result = testing::finish();
  MPI_Finalize();
  return result;
}
