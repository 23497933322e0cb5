// T-joint of solid-shell elements (doc/formulation.md, "Solid-shell
// element"): a web welded to a plating strip, the web's cells sharing the
// nodes of the plating's top face (GridGenerator::merge_triangulations),
// as a cantilever T-beam. Plating 0.3 m x 20 mm, web 0.3 m x 14 mm, L =
// 2.25 m in 225 mm elements; the plating has a 14 mm wide row of cells
// under the web (the joint cells), whose thickness direction is the web's
// and whose second short direction (the plating thickness) is mass-scaled
// too. Elastic hull steel, quasi-static (ramp + dynamic relaxation).
//
// Reference: Timoshenko beam theory of the T-section, tip deflection
// P L³ / (3 E I) + P L / (G A_web), within 5 % -- the joint must carry the
// shear flow between web and plating (a web not attached to the plating
// would give the sum of the parts' own I, 3 times softer). Also: rigid translation
// keeps its mass (total lumped mass = ρ V) with the joint's coupled pair
// groups, and the run is stable at the in-plane step.

#include <deal.II/grid/grid_generator.h>

#include "shell_driver.h"
#include "tests.h"

using testing::check;
using testing::fmt;

namespace
{
  constexpr double L = 2.25, b_f = 0.3, t_f = 0.02, h_w = 0.3, t_w = 0.014;
  constexpr double E = 2.1e11, nu = 0.3, rho = 7890;
} // namespace

int
main()
{
  dealii::Triangulation<3>  plating, web, mesh;
  const std::vector<double> along(10, L / 10);
  const double              side = (b_f - t_w) / 2;
  dealii::GridGenerator::subdivided_hyper_rectangle(plating, {along, {side, t_w, side}, {t_f}},
                                                    dealii::Point<3>(0, -b_f / 2, 0),
                                                    dealii::Point<3>(L, b_f / 2, t_f));
  dealii::GridGenerator::subdivided_hyper_rectangle(web, {along, {t_w}, {h_w / 2, h_w / 2}},
                                                    dealii::Point<3>(0, -t_w / 2, t_f),
                                                    dealii::Point<3>(L, t_w / 2, t_f + h_w));
  dealii::GridGenerator::merge_triangulations(plating, web, mesh, 1e-9);
  check(mesh.n_vertices() == plating.n_vertices() + web.n_vertices() - 2 * 11,
        "web and plating share the " + std::to_string(2 * 11) + " nodes of the joint line");

  IceImpact::Solver::ElementSettings settings;
  testing::ShellDriver model(mesh, testing::hull_steel(false), settings);
  const double volume = L * (b_f * t_f + t_w * h_w);
  check(testing::relatively_close(model.total_mass(), rho * volume, 1e-12),
        "translational mass " + fmt(model.total_mass(), 6) + " kg = rho V (added mass " +
          fmt(model.added_mass(), 5) + " kg on the thickness modes only)");

  const double tol = 1e-9;
  for (unsigned int k = 0; k < model.n_nodes; ++k)
    {
      const dealii::Point<3> x = model.position(k);
      if (x[0] < tol)
        {
          model.prescribe(k, 0);
          model.prescribe(k, 2);
          if (std::abs(x[1]) < t_w)
            model.prescribe(k, 1);
        }
    }
  // Section properties of the T (plating including the joint cells).
  const double A_f = b_f * t_f, A_w = t_w * h_w;
  const double z_c = (A_f * t_f / 2 + A_w * (t_f + h_w / 2)) / (A_f + A_w);
  const double I   = b_f * t_f * t_f * t_f / 12 + A_f * std::pow(z_c - t_f / 2, 2) +
                   t_w * h_w * h_w * h_w / 12 + A_w * std::pow(t_f + h_w / 2 - z_c, 2);
  const double G = E / (2 * (1 + nu)), P = 2e4;
  const double theory = P * L * L * L / (3 * E * I) + P * L / (G * A_w);
  const double omega  = 3.516 * std::sqrt(E * I / (rho * (A_f + A_w) * L * L * L * L));
  const auto   tip    = model.nodes([](const auto &x) { return x[0] > L - 1e-9; });
  const double ramp_T = 6 * M_PI / omega;
  model.run(ramp_T + 14 / omega,
            [&](const double time, auto &f) {
              const double s = time >= ramp_T ? 1. : 0.5 * (1 - std::cos(M_PI * time / ramp_T));
              for (const unsigned int k : tip)
                f[3 * k + 2] -= s * P / tip.size();
            },
            2 * omega);
  const double w = -model.mean_displacement(tip, 2);
  testing::log() << model.steps << " steps of " << fmt(model.dt) << " s\n";
  check(testing::relatively_close(w, theory, 0.05),
        "T-beam tip deflection " + fmt(w * 1e3, 5) + " mm, beam theory " + fmt(theory * 1e3, 5) +
          " mm (error " + fmt(100 * (w / theory - 1), 2) + " %, within 5 %)");
  check(model.max_speed() < 1e-3 * theory, "at rest at the end (stable, quasi-static)");
  return testing::finish();
}
