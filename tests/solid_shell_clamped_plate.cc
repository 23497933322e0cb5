// Clamped square plate under uniform pressure, solid-shell elements one
// through the thickness (doc/formulation.md, "Solid-shell element"):
// a = 3.4 m, t = 20 mm, elastic hull steel (E = 210 GPa, ν = 0.3). The
// quarter plate with two symmetry planes, 8 x 8 elements of 212.5 mm.
// Quasi-static by a slow ramp of the pressure and dynamic relaxation,
// selective mass scaling on. Reference (Timoshenko & Woinowsky-Krieger,
// Table 35): w_max = 0.00126 q a⁴ / D, D = E t³ / (12 (1 - ν²)), within 5 %.
// q = 500 Pa keeps w_max / t = 0.03, where membrane stiffening is
// negligible. Also: the same with 3 Gauss points through the thickness
// (elastic bending needs 2).

#include <deal.II/grid/grid_generator.h>

#include "shell_driver.h"
#include "tests.h"

using testing::check;
using testing::fmt;

namespace
{
  constexpr double a = 3.4, t = 0.02, q = 500;
  constexpr double E = 2.1e11, nu = 0.3, rho = 7890;

  double
  centre_deflection(const unsigned int thickness_points, double &added_fraction, double &dt)
  {
    dealii::Triangulation<3> mesh;
    dealii::GridGenerator::subdivided_hyper_rectangle(mesh, {8, 8, 1}, dealii::Point<3>(0, 0, 0),
                                                      dealii::Point<3>(a / 2, a / 2, t));
    IceImpact::Solver::ElementSettings     settings;
    IceImpact::Solver::SolidShellSettings shell;
    shell.thickness_points = thickness_points;
    testing::ShellDriver model(mesh, testing::hull_steel(false), settings, shell);
    const double         tol = 1e-9;
    for (unsigned int k = 0; k < model.n_nodes; ++k)
      {
        const dealii::Point<3> x = model.position(k);
        if (x[0] < tol || x[1] < tol) // clamped edges
          for (unsigned int c = 0; c < 3; ++c)
            model.prescribe(k, c);
        if (x[0] > a / 2 - tol) // symmetry planes through the centre
          model.prescribe(k, 0);
        if (x[1] > a / 2 - tol)
          model.prescribe(k, 1);
      }
    // Pressure on the top face: a quarter of each face's area per vertex.
    std::vector<double> load(model.n_nodes, 0.);
    for (const auto &cell : mesh.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        if (cell->vertex(v)[2] > t - tol)
          load[cell->vertex_index(v)] -= q * cell->measure() / t / 4;
    const double D      = E * t * t * t / (12 * (1 - nu * nu));
    const double omega  = 35.99 / (a * a) * std::sqrt(D / (rho * t)); // first mode
    const double ramp_T = 6 * M_PI / omega;
    model.run(ramp_T + 12 / omega,
              [&](const double time, auto &f) {
                const double s = time >= ramp_T ? 1. : 0.5 * (1 - std::cos(M_PI * time / ramp_T));
                for (unsigned int k = 0; k < model.n_nodes; ++k)
                  f[3 * k + 2] += s * load[k];
              },
              2 * omega);
    const auto centre = model.nodes([&](const auto &x) {
      return x[0] > a / 2 - tol && x[1] > a / 2 - tol;
    });
    added_fraction = model.added_mass() / model.total_mass();
    dt             = model.dt;
    return -model.mean_displacement(centre, 2);
  }
} // namespace

int
main()
{
  const double D      = E * t * t * t / (12 * (1 - nu * nu));
  const double theory = 0.00126 * q * a * a * a * a / D;
  for (const unsigned int n : {5u, 3u})
    {
      double       added, dt;
      const double w = centre_deflection(n, added, dt);
      if (n == 5)
        testing::log() << "time step " << fmt(dt) << " s, added mass " << fmt(100 * added, 4)
                       << " % of the plate mass\n";
      check(testing::relatively_close(w, theory, 0.05),
            std::to_string(n) + " thickness points: w_max " + fmt(w * 1e3, 5) +
              " mm, 0.00126 q a^4/D = " + fmt(theory * 1e3, 5) + " mm (error " +
              fmt(100 * (w / theory - 1), 2) + " %, within 5 %)");
    }
  return testing::finish();
}
