// A follower pressure on a boundary and mass-proportional damping
// (doc/formulation.md, "Pressure and mass damping"): a thick hollow sphere,
// a = 1 m, b = 2 m, 3072 cells of linear elastic ice (8 across the wall),
// under an internal pressure ramped
// to 1 MPa over 20 ms and held, damped to rest with α = 10⁴ /s. Reference:
// Lamé's solution, u(r) = p a³ / (E (b³ - a³)) [(1 - 2ν) r + (1 + ν) b³ /
// (2 r²)]. Checks: the mean radial displacement of the inner and the outer
// surface within 2 % of u(a) and u(b); the pressure's work equals the
// strain energy plus the damping dissipation (the balance within 10⁻³);
// the kinetic energy at the end below 10⁻⁴ of the work (at rest).

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/manifold_lib.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <deal.II/base/function_parser.h>

#include <cmath>

#include "elastic_material.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  constexpr double a = 1, b = 2, E = 9.5e9, nu = 0.3, p = 1e6;

  std::vector<Solver::Body> bodies(1);
  bodies[0].name     = "shell";
  bodies[0].material = testing::linear_elastic(E, nu, 900);
  // Boundary ids 0 (inner) and 1 (outer); refined on the spherical
  // manifold, then flattened: the solver takes a body's coarse cells.
  dealii::Triangulation<3> shell;
  dealii::GridGenerator::hyper_shell(shell, dealii::Point<3>(), a, b, 6, true);
  shell.refine_global(3);
  auto mesh = std::make_shared<dealii::Triangulation<3>>();
  dealii::GridGenerator::flatten_triangulation(shell, *mesh);
  bodies[0].mesh = mesh;
  auto &bc       = bodies[0].boundary_conditions;
  bc.pressure_boundaries = {0};
  auto pressure  = std::make_shared<dealii::FunctionParser<3>>(1);
  pressure->initialize("x,y,z,t", "1e6*min(t/0.02, 1)", {}, true);
  bc.pressure     = pressure;
  bc.mass_damping = 1e4;

  Solver::ElementSettings element;
  Solver::TimeSettings    time;
  time.end_time = 0.04;
  Solver::ExplicitSolver solver(MPI_COMM_WORLD, bodies, {}, element, time);
  solver.setup();
  while (!solver.finished())
    solver.advance();

  // Mean radial displacement of the nodes on each surface.
  const auto &X = solver.get_reference_position();
  const auto &u = solver.get_displacement();
  double      sum[2] = {0, 0}, count[2] = {0, 0};
  for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
    {
      const dealii::Point<3> x(X.local_element(i), X.local_element(i + 1), X.local_element(i + 2));
      const double           r = x.norm();
      for (unsigned int s = 0; s < 2; ++s)
        if (std::abs(r - (s == 0 ? a : b)) < 1e-6)
          {
            double ur = 0;
            for (unsigned int c = 0; c < 3; ++c)
              ur += u.local_element(i + c) * x[c] / r;
            sum[s] += ur;
            count[s] += 1;
          }
    }
  const auto lame = [&](const double r) {
    return p * a * a * a / (E * (b * b * b - a * a * a)) *
           ((1 - 2 * nu) * r + (1 + nu) * b * b * b / (2 * r * r));
  };
  for (unsigned int s = 0; s < 2; ++s)
    {
      const double r = s == 0 ? a : b, mean = sum[s] / count[s];
      check(testing::relatively_close(mean, lame(r), 0.02),
            std::string(s == 0 ? "inner" : "outer") + " surface: radial displacement " +
              fmt(mean * 1e6, 4) + " um, Lame " + fmt(lame(r) * 1e6, 4) + " um (within 2 %)");
    }
  const Solver::EnergyBalance e = solver.energies();
  check(std::abs(e.relative_error()) <= 1e-3,
        "pressure work = strain energy + damping + kinetic, balance within 1e-3 (" +
          fmt(e.relative_error(), 1) + ")");
  check(e.damping > 0 && e.kinetic < 1e-4 * e.external_work,
        "the damping dissipated " + fmt(e.damping / e.external_work, 2) +
          " of the work, and the shell is at rest (kinetic below 1e-4 of it)");
  return testing::finish();
}
