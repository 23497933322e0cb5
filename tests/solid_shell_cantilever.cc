// Cantilever strip of solid-shell elements, one element through the
// thickness (doc/formulation.md, "Solid-shell element"): L = 2.25 m,
// b = 0.45 m, t = 14 mm, 10 x 2 x 1 elements of 225 mm, elastic hull steel.
// Quasi-static by a slow load ramp and dynamic relaxation, with the
// selective mass scaling of the thickness modes on.
//
// 1. End load P: tip deflection P L³ / (3 E I), I = b t³ / 12, within 3 %.
//    A beam clamp: the root holds u_x of all its nodes (no rotation) but
//    u_y and u_z only on its centre line, so that the section may contract
//    and curve anticlastically as in beam theory (holding u_z across the
//    width stiffens the root towards the plate E / (1 - ν²): -2.4 %).
// 2. End torque T (opposite forces on the tip's long edges), root free to
//    warp: twist rate T / (G J), J = (b t³ / 3)(1 - 0.630 t / b) (thin
//    strip with the edge correction; Timoshenko & Goodier §109), within
//    5 %, measured between x = 0.45 and 1.8 m; hourglass work below 5 % of
//    the external work (no hourglass growth, no locking).

#include <deal.II/grid/grid_generator.h>

#include "shell_driver.h"
#include "tests.h"

using testing::check;
using testing::fmt;

namespace
{
  constexpr double L = 2.25, b = 0.45, t = 0.014;
  constexpr double E = 2.1e11, nu = 0.3;

  dealii::Triangulation<3>
  strip()
  {
    dealii::Triangulation<3> mesh;
    dealii::GridGenerator::subdivided_hyper_rectangle(mesh, {10, 2, 1}, dealii::Point<3>(0, 0, 0),
                                                      dealii::Point<3>(L, b, t));
    return mesh;
  }

  /** Smooth ramp 0 -> 1 over [0, T]. */
  double
  ramp(const double time, const double T)
  {
    return time >= T ? 1. : 0.5 * (1 - std::cos(M_PI * time / T));
  }
} // namespace

int
main()
{
  const dealii::Triangulation<3> mesh = strip();
  IceImpact::Solver::ElementSettings settings;
  const double EI = E * b * t * t * t / 12, G = E / (2 * (1 + nu));
  // First bending mode ω = 3.516 sqrt(EI / (ρ A L⁴)) ≈ 14.5 rad/s: damp near critically.
  const double omega   = 3.516 * std::sqrt(EI / (7890 * b * t * L * L * L * L));
  const double ramp_T  = 0.4, end = 2.0, damping = 2 * omega;

  {
    testing::ShellDriver model(mesh, testing::hull_steel(false), settings);
    const auto root = model.nodes([](const auto &x) { return x[0] < 1e-9; });
    for (const unsigned int k : root)
      {
        model.prescribe(k, 0);
        if (std::abs(model.position(k)[1] - b / 2) < 1e-9)
          {
            model.prescribe(k, 1);
            model.prescribe(k, 2);
          }
      }
    const auto   tip = model.nodes([](const auto &x) { return x[0] > L - 1e-9; });
    const double P   = 100;
    model.run(end,
              [&](const double time, auto &f) {
                for (const unsigned int k : tip)
                  f[3 * k + 2] += ramp(time, ramp_T) * P / tip.size();
              },
              damping);
    const double w      = model.mean_displacement(tip, 2);
    const double theory = P * L * L * L / (3 * EI);
    testing::log() << "bending: " << model.steps << " steps of " << fmt(model.dt) << " s, added mass "
                   << fmt(100 * model.added_mass() / model.total_mass(), 3) << " % of "
                   << fmt(model.total_mass()) << " kg\n";
    check(testing::relatively_close(w, theory, 0.03),
          "end load: tip deflection " + fmt(w * 1e3, 5) + " mm, P L^3/(3EI) = " +
            fmt(theory * 1e3, 5) + " mm (error " + fmt(100 * (w / theory - 1), 2) +
            " %, within 3 %)");
    check(model.max_speed() < 1e-3 * theory, "bending: at rest at the end (quasi-static)");
  }

  {
    testing::ShellDriver model(mesh, testing::hull_steel(false), settings);
    const auto root = model.nodes([](const auto &x) { return x[0] < 1e-9; });
    for (const unsigned int k : root)
      {
        model.prescribe(k, 1);
        model.prescribe(k, 2);
        if (std::abs(model.position(k)[1] - b / 2) < 1e-9)
          model.prescribe(k, 0);
      }
    const auto   tip  = model.nodes([](const auto &x) { return x[0] > L - 1e-9; });
    const double T    = 700; // N m
    const double J    = b * t * t * t / 3 * (1 - 0.630 * t / b);
    const auto   edge = [&](const double x, const double y) {
      return model.nodes([=](const auto &p) { return std::abs(p[0] - x) < 1e-9 && std::abs(p[1] - y) < 1e-9; });
    };
    const auto plus = edge(L, b), minus = edge(L, 0);
    double     external_work = 0;
    model.run(end,
              [&](const double time, auto &f) {
                const double F = ramp(time, ramp_T) * T / b / plus.size();
                for (const unsigned int k : plus)
                  f[3 * k + 2] += F;
                for (const unsigned int k : minus)
                  f[3 * k + 2] -= F;
              },
              damping);
    // Twist at x: (w(x, b) - w(x, 0)) / b.
    const auto twist = [&](const double x) {
      return (model.mean_displacement(edge(x, b), 2) - model.mean_displacement(edge(x, 0), 2)) / b;
    };
    const double rate   = (twist(1.8) - twist(0.45)) / 1.35;
    const double theory = T / (G * J);
    external_work       = 0.5 * T * twist(L);
    testing::log() << "torsion: twist at the tip " << fmt(twist(L), 4) << " rad, T L/(GJ) = "
                   << fmt(theory * L, 4) << " rad\n";
    check(testing::relatively_close(rate, theory, 0.05),
          "end torque: twist rate " + fmt(rate, 5) + " rad/m, T/(GJ) = " + fmt(theory, 5) +
            " rad/m (error " + fmt(100 * (rate / theory - 1), 2) + " %, within 5 %)");
    check(std::abs(model.hourglass_work) < 0.05 * external_work,
          "torsion: hourglass work " + fmt(100 * model.hourglass_work / external_work, 2) +
            " % of the external work (below 5 %)");
  }
  return testing::finish();
}
