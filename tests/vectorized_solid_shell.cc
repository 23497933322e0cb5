// The vectorised solid-shell kernel ('Element/Vectorized kernel': one
// element per SIMD lane in the kinematics and the stress and hourglass
// resultants; doc/formulation.md, "Solid-shell element") against the
// scalar kernel, the same source instantiated for one lane: a clamped
// plate strip of 13 x 3 solid shells (39 elements: a batch of 32 and a
// short one, so lane groups are cut short) of J2 steel with a low failure
// strain, whose centre line is driven down through plastic collapse until
// elements fail, so that elastic, plastic, failing and failed elements
// share lane groups. Reference: the scalar run -- the centre reaction at
// every step must agree to 1e-12 of its peak, each element's internal,
// plastic and hourglass energy at the end (sums over every step) to 1e-10
// of their peaks, and each element must fail at the same step (the same
// arithmetic, lane by lane, up to how the compiler contracts multiply-adds).

#include <deal.II/grid/grid_generator.h>

#include <algorithm>
#include <cmath>

#include "shell_driver.h"
#include "tests.h"

using testing::check;
using testing::fmt;

namespace
{
  constexpr double L = 0.9, b = 0.3, t = 0.02;

  struct Result
  {
    std::vector<double>       reaction;                 ///< at every step
    std::vector<double>       internal, plastic, hourglass; ///< per element, at the end
    std::vector<unsigned int> failed_at;                ///< step of failure per element (0: never)
  };

  Result
  run(const bool vectorized)
  {
    dealii::Triangulation<3> mesh;
    dealii::GridGenerator::subdivided_hyper_rectangle(mesh, {13, 3, 1}, dealii::Point<3>(0, 0, 0),
                                                      dealii::Point<3>(L, b, t));
    IceImpact::Solver::ElementSettings settings;
    settings.vectorized = vectorized;
    testing::ShellDriver model(mesh, testing::hull_steel(true, "  set Failure strain = 0.02\n"), settings);
    const double              tol = 1e-9, w_end = 4 * t, duration = 0.1;
    std::vector<unsigned int> centre;
    for (unsigned int k = 0; k < model.n_nodes; ++k)
      {
        const dealii::Point<3> x = model.position(k);
        if (x[0] < tol || x[0] > L - tol)
          for (unsigned int c = 0; c < 3; ++c)
            model.prescribe(k, c);
        if (std::abs(x[0] - 6 * L / 13) < tol)
          {
            model.prescribe(k, 2, -w_end / duration);
            centre.push_back(k);
          }
      }
    Result result;
    result.failed_at.assign(model.elements.size(), 0);
    model.run(duration, [](double, auto &) {}, 0., [&]() {
      result.reaction.push_back(model.reaction_sum(centre, 2));
      for (unsigned int e = 0; e < model.elements.size(); ++e)
        if (model.elements.states[e].failed && result.failed_at[e] == 0)
          result.failed_at[e] = model.steps;
    });
    for (unsigned int e = 0; e < model.elements.size(); ++e)
      {
        result.internal.push_back(model.elements.internal_energy[e]);
        result.plastic.push_back(model.elements.plastic_energy[e]);
        result.hourglass.push_back(model.elements.hourglass_energy[e]);
      }
    return result;
  }

  /** max |a - b| over max |b|. */
  double
  worst(const std::vector<double> &a, const std::vector<double> &b)
  {
    double peak = 0, difference = 0;
    for (unsigned int i = 0; i < b.size(); ++i)
      {
        peak       = std::max(peak, std::abs(b[i]));
        difference = std::max(difference, std::abs(a[i] - b[i]));
      }
    return a.size() == b.size() && peak > 0 ? difference / peak : 1.;
  }
} // namespace

int
main()
{
  const Result scalar = run(false), lanes = run(true);
  const auto   n_failed =
    std::count_if(scalar.failed_at.begin(), scalar.failed_at.end(), [](const unsigned int s) { return s > 0; });
  double peak_plastic = 0;
  for (const double w : scalar.plastic)
    peak_plastic = std::max(peak_plastic, w);
  check(n_failed > 0 && n_failed < static_cast<long>(scalar.failed_at.size()) && peak_plastic > 0,
        "the scalar run yields and fails some elements, not all (" + std::to_string(n_failed) + " of " +
          std::to_string(scalar.failed_at.size()) + " fail)");
  check(worst(lanes.reaction, scalar.reaction) <= 1e-12,
        "centre reaction at every step equals the scalar kernel's to 1e-12 of its peak (" +
          std::to_string(scalar.reaction.size()) + " steps)");
  // The energies are sums over every step: round-off of 1e-16 per step
  // (the compiler contracts multiply-adds differently in the two forms)
  // adds up over the run's steps.
  check(worst(lanes.internal, scalar.internal) <= 1e-10 && worst(lanes.plastic, scalar.plastic) <= 1e-10 &&
          worst(lanes.hourglass, scalar.hourglass) <= 1e-10,
        "every element's internal, plastic and hourglass energy, summed over the steps, equal the scalar "
        "kernel's to 1e-10 of their peaks");
  check(lanes.failed_at == scalar.failed_at, "every element fails at the same step as in the scalar run");
  return testing::finish();
}
