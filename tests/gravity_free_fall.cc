// Gravity (doc/formulation.md, "Gravity"): an elastic 0.1 m cube thrown at
// v0 = (1, 0, 2) m/s under g = (0, 0, -9.81) m/s², no supports, no
// contact. Reference: the parabola of a point mass, x = v0 t + ½ g t², for
// its centre of mass (a uniform body force does not strain the body).
// Checks after 20 ms: the centre of mass on the parabola within 0.1 % of
// its travel; the work of gravity (external work) equals the potential
// energy lost, M g·Δx, within 0.1 % (the first step starts from f^0 = 0,
// an O(Δt) difference); the energy balance closes to round-off (1e-9),
// as the trapezoidal work of a constant force and the central-difference
// kinetic energy agree exactly.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const dealii::Tensor<1, 3> g({0., 0., -9.81}), v0({1., 0., 2.});
  constexpr double           end_time = 0.02;

  dealii::ParameterHandler prm;
  Material::declare_parameters(prm);
  prm.parse_input_from_string(R"(
    subsection Material models
      subsection linear elastic
        set Young's modulus = 9.5e9
        set Poisson's ratio = 0.3
        set Density         = 900
      end
    end
  )");
  auto mesh = std::make_shared<dealii::Triangulation<3>>();
  dealii::GridGenerator::subdivided_hyper_cube(*mesh, 2, 0, 0.1);
  Solver::Body body;
  body.mesh     = mesh;
  body.material = Material::create("linear elastic", prm);
  body.boundary_conditions.gravity          = g;
  body.boundary_conditions.initial_velocity = v0;
  Solver::TimeSettings time;
  time.end_time = end_time;
  Solver::ExplicitSolver solver(MPI_COMM_WORLD, {body}, {}, Solver::ElementSettings(), time);
  solver.setup();
  while (!solver.finished())
    solver.advance();

  // Centre-of-mass displacement.
  const auto &          u = solver.get_displacement();
  const auto &          m = solver.get_mass();
  dealii::Tensor<1, 3> moment;
  for (unsigned int i = 0; i < u.locally_owned_size(); ++i)
    moment[i % 3] += m.local_element(i) * u.local_element(i);
  for (unsigned int c = 0; c < 3; ++c)
    moment[c] = dealii::Utilities::MPI::sum(moment[c], MPI_COMM_WORLD);
  const double               mass      = solver.total_mass();
  const double               t         = solver.get_time();
  const dealii::Tensor<1, 3> travel    = moment / mass;
  const dealii::Tensor<1, 3> reference = v0 * t + 0.5 * g * t * t;
  const Solver::EnergyBalance e        = solver.energies();

  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      check((travel - reference).norm() <= 1e-3 * reference.norm(),
            "centre of mass on the parabola: (" + fmt(travel[0] * 1e3, 4) + ", " +
              fmt(travel[2] * 1e3, 4) + ") mm, reference (" + fmt(reference[0] * 1e3, 4) + ", " +
              fmt(reference[2] * 1e3, 4) + ") mm (within 0.1%)");
      const double potential_lost = mass * (g * travel);
      check(testing::relatively_close(e.external_work, potential_lost, 1e-3),
            "work of gravity " + fmt(e.external_work, 4) + " J = M g.dx " + fmt(potential_lost, 4) +
              " J (within 0.1%)");
      check(std::abs(e.relative_error()) < 1e-9, "energy balance closes to 1e-9");
    }
  return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0 ? testing::finish() : 0;
}
