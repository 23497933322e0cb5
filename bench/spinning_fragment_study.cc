// Study tool of doc/formulation.md ("Small spinning fragments"): the energy
// drift of a free block of n x n x n one-point hexahedra of 0.15 m (linear
// elastic ice, E = 9.5 GPa, nu = 0.3, rho = 900) that spins at omega about
// the axis (1, 0, 1)/sqrt(2) and vibrates (an initial stretch rate of
// 0.5 /s along x), for n = 1..4 and several time-step safety factors.
// Nothing acts on the block, so its energy must stay what it was after the
// first step; the tool prints how far it drifts.
//
//   spinning-fragment-study [steps] [omega]      (defaults 20000, 20 rad/s)

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <string>

using namespace IceImpact;

namespace
{
  struct Drift
  {
    double time_step = 0, energy = 0, relative = 0, peak = 0;
    bool   inverted  = false;
  };


  Drift
  spin(const unsigned int n, const double omega, const double safety, const unsigned int steps)
  {
    constexpr double h    = 0.15;
    const double     a    = n * h;
    auto             mesh = std::make_shared<dealii::Triangulation<3>>();
    dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {n, n, n},
                                                      dealii::Point<3>(-a / 2, -a / 2, -a / 2),
                                                      dealii::Point<3>(a / 2, a / 2, a / 2));
    dealii::ParameterHandler prm;
    Material::declare_parameters(prm);
    Solver::BoundaryConditions::declare_parameters(prm);
    const double       w = omega / std::sqrt(2.);
    std::ostringstream velocity;
    velocity << std::setprecision(17) << -w << "*y + 0.5*x; " << w << "*(x - z); " << w << "*y";
    prm.parse_input_from_string(
      "subsection Material models\n subsection linear elastic\n  set Young's modulus = 9.5e9\n"
      "  set Poisson's ratio = 0.3\n  set Density = 900\n end\nend\n"
      "subsection Boundary conditions\n set Initial velocity function = " + velocity.str() +
      "\nend\n");
    Solver::Body block;
    block.name     = "fragment";
    block.mesh     = mesh;
    block.material = Material::create("linear elastic", prm);
    block.boundary_conditions.parse_parameters(prm);
    Solver::TimeSettings time;
    time.end_time      = 1e3;
    time.safety_factor = safety;
    Solver::ExplicitSolver solver(MPI_COMM_WORLD, {block}, {}, Solver::ElementSettings(), time);
    solver.setup();

    Drift result;
    result.time_step = solver.get_time_step();
    try
      {
        solver.advance();
        const auto   first     = solver.energies();
        const double reference = first.total() - first.external_work;
        result.energy          = reference;
        for (unsigned int s = 1; s < steps; ++s)
          {
            solver.advance();
            const auto E   = solver.energies();
            const double d = (E.total() - E.external_work - reference) / reference;
            result.relative = d;
            result.peak     = std::max(result.peak, std::abs(d));
          }
      }
    catch (const Solver::InstabilityError &)
      {
        result.inverted = true;
      }
    return result;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int steps = argc > 1 ? std::atoi(argv[1]) : 20000;
  const double       omega = argc > 2 ? std::atof(argv[2]) : 20.;
  std::printf("free block of n^3 hexahedra of 0.15 m, spin %.3g rad/s, stretch rate 0.5 /s, %u steps\n",
              omega, steps);
  std::printf("%3s %7s %11s %12s %14s %12s\n", "n", "safety", "step [us]", "energy [J]",
              "drift at end", "largest");
  for (const unsigned int n : {1u, 2u, 3u, 4u})
    for (const double safety : {0.9, 0.6, 0.3})
      {
        const Drift d = spin(n, omega, safety, steps);
        if (d.inverted)
          std::printf("%3u %7.2f %11.4g %12s %14s %12s\n", n, safety, d.time_step * 1e6, "-",
                      "inverted", "-");
        else
          std::printf("%3u %7.2f %11.4g %12.5g %14.3e %12.3e\n", n, safety, d.time_step * 1e6,
                      d.energy, d.relative, d.peak);
      }
}
