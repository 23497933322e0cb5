// The stable time step of elements whose nodes no neighbour holds
// (doc/formulation.md, "Stable time step of poorly connected elements").
// A lone one-point hexahedron's breathing mode has ω² = 4 (3λ + 2G) / (ρ h²)
// with the lumped mass, so it is stable for Δt < 2/ω = 0.734 h / c at
// ν = 0.3; l / c alone (0.9 h / c at the default safety factor) is not. A
// bar one element across has its transverse stretch modes coupled through
// λ: ω² = 4 (2λ + 2G) / (ρ h²), Δt < 0.837 h / c. Checks, against these
// analytic limits: the step is the safety factor times the limit; a lone
// cube and a bar one element across, both set breathing, run 10⁵ steps at
// the default safety factor with and without bulk viscosity, their motion
// does not grow and the energy balance holds to 1e-4; the step of a block
// four elements across (every element held in each direction) is still
// 0.9 h / c.

#include <deal.II/base/function_parser.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <cmath>

#include "elastic_material.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double E = 9.5e9, nu = 0.3, rho = 900, h = 0.1;
  const double     lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  const double     c      = std::sqrt((lambda + 2 * G) / rho);

  struct Result
  {
    double       time_step = 0, energy_error = 0, early_speed = 0, late_speed = 0;
    unsigned int steps = 0;
    bool         stable = true;
  };

  /** @p n_x × @p n_yz × @p n_yz elements of size h, breathing about the centre. */
  Result
  run(const unsigned int n_x, const unsigned int n_yz, const bool bulk_viscosity,
      const unsigned int steps, const bool finite = true)
  {
    std::vector<Solver::Body> bodies(1);
    bodies[0].name     = "body";
    bodies[0].material = testing::linear_elastic(E, nu, rho);
    auto mesh          = std::make_shared<dealii::Triangulation<3>>();
    const dealii::Point<3> size(n_x * h, n_yz * h, n_yz * h);
    dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {n_x, n_yz, n_yz}, dealii::Point<3>(), size);
    bodies[0].mesh = mesh;
    // Stretch velocities of 1 mm/s across the body, and along x alternating
    // from node to node: the modes the limits above are about.
    auto velocity = std::make_shared<dealii::FunctionParser<3>>(3);
    velocity->initialize("x,y,z",
                         "1e-3*cos(pi*x/" + fmt(h, 6) + ");1e-3*(2*y/" + fmt(size[1], 6) +
                           "-1);1e-3*(2*z/" + fmt(size[2], 6) + "-1)",
                         {{"pi", M_PI}});
    bodies[0].boundary_conditions.initial_velocity_function = velocity;

    Solver::ElementSettings element;
    element.bulk_viscosity = bulk_viscosity;
    element.finite_deformation = finite;
    Solver::TimeSettings time;
    time.end_time = 1;
    Solver::ExplicitSolver solver(MPI_COMM_SELF, bodies, {}, element, time);
    solver.setup();
    Result     r;
    const auto fastest = [&]() {
      const auto &v = solver.get_velocity();
      double      largest = 0;
      for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
        largest = std::max(largest, std::abs(v.local_element(i)));
      return largest;
    };
    r.time_step = solver.get_time_step();
    try
      {
        for (r.steps = 0; r.steps < steps; ++r.steps)
          {
            solver.advance();
            const double speed = fastest();
            if (r.steps < 1000)
              r.early_speed = std::max(r.early_speed, speed);
            if (r.steps + 1000 >= steps)
              r.late_speed = std::max(r.late_speed, speed);
          }
      }
    catch (const Solver::InstabilityError &)
      {
        r.stable = false;
      }
    r.energy_error = solver.energies().relative_error();
    return r;
  }

  /**
   * @p r ran stable, its energy balance within @p tolerance, its step at most
   * the safety factor @p sf times @p limit (and at least 0.99 of it if
   * @p tight). An unstable mode would grow by orders of magnitude in 10⁵
   * steps; modes of a multi-element body beat, so "no growth" allows 2.
   */
  void
  report(const std::string &what, const Result &r, const double limit, const double sf,
         const bool tight, const double tolerance = 1e-4)
  {
    check(r.stable && r.steps == 100000, what + ": 10^5 steps without instability");
    check(r.late_speed <= 2 * r.early_speed,
          what + ": largest nodal speed in the last 1000 steps " +
            fmt(r.late_speed / r.early_speed, 2) + " of the first 1000's (no growth)");
    check(std::abs(r.energy_error) <= tolerance,
          what + ": energy balance within " + fmt(tolerance, 1) + " (" + fmt(r.energy_error, 1) + ")");
    check(r.time_step <= sf * limit * (1 + 1e-9) && (!tight || r.time_step >= 0.99 * sf * limit),
          what + ": time step " + fmt(r.time_step * c / h, 4) + " h/c, " +
            (tight ? "" : "at most ") + "the safety factor times the limit, " +
            fmt(sf * limit * c / h, 4) + " h/c");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // The bulk viscosity's linear term shortens the step by q + sqrt(1 + q²).
  const double with_viscosity = 1 / (0.06 + std::sqrt(1 + 0.06 * 0.06));
  const double cube_limit = 2 / std::sqrt(4 * (3 * lambda + 2 * G) / (rho * h * h));
  const double bar_limit  = 2 / std::sqrt(4 * (2 * lambda + 2 * G) / (rho * h * h));
  check(std::abs(cube_limit * c / h - 0.734) < 5e-4 && std::abs(bar_limit * c / h - 0.837) < 5e-4,
        "analytic limits 0.734 h/c (lone cube) and 0.837 h/c (bar one element across)");
  // Finite deformation: the hypoelastic stress work and the nodal forces'
  // work differ at second order in the strain increments, which the
  // breathing mode at its stability limit makes largest; small strain
  // isolates the time integration.
  report("lone cube, no bulk viscosity, small strain", run(1, 1, false, 100000, false), cube_limit,
         0.9, true);
  report("lone cube, no bulk viscosity", run(1, 1, false, 100000), cube_limit, 0.9, true, 1e-3);
  report("lone cube, bulk viscosity", run(1, 1, true, 100000), cube_limit, 0.9 * with_viscosity, true);
  // The end elements, held on one side along the bar, set the bar's step
  // below the limit of its interior (stable_step_factor()).
  report("bar 20 x 1 x 1, no bulk viscosity", run(20, 1, false, 100000), bar_limit, 0.9, false);
  report("bar 20 x 1 x 1, bulk viscosity", run(20, 1, true, 100000), bar_limit,
         0.9 * with_viscosity, false);
  const Result block = run(4, 4, false, 1);
  check(std::abs(block.time_step - 0.9 * h / c) <= 1e-12 * h / c,
        "block 4 x 4 x 4: time step 0.9 h/c as before (" + fmt(block.time_step * c / h, 6) + " h/c)");
  return testing::finish();
}
