// Selective mass scaling of solid-shell elements through the explicit
// solver (doc/formulation.md, "Selective mass scaling"): a free steel
// plate of 4 x 4 x 1 elements of 225 mm x 225 mm x 20 mm ('Element
// technology = solid shell', J2 hull steel) whose top face starts moving
// away from its bottom face (v = 1 m/s across the thickness: the
// thickness modes the scaling slows down), under gravity.
//
// Checks against independent references:
// - the stable step follows from the in-plane size: 0.9 l / c_s / (C_l +
//   sqrt(1 + C_l²)) with l = 225 mm and c_s = sqrt(3K/ρ), the speed of an
//   element's fastest mode once the thickness strain is slowed down
//   (doc/formulation.md); without mass scaling from the thickness (20 mm)
//   and c = sqrt((λ + 2G)/ρ);
// - it is not smaller than the step of ice at 50 mm (E = 9.5 GPa, ν = 0.3,
//   ρ = 900 as in the iceberg prm files);
// - the translational mass is unchanged: Σ m = ρ V, and the momentum
//   follows the impulse of gravity exactly, Σ m v = Σ m v0 + M g t
//   (the added matrix has zero column sums);
// - the added mass is what the pair masses say: Σ 8 β with
//   1 + 16 β / (ρ V) = (225 / 20)²;
// - the run at that step is stable and the energy balance, with the
//   added kinetic energy of the pairs, closes (1 and 2 ranks). (At the
//   step of c = sqrt((λ + 2G)/ρ), 1.36 times longer, the run blows up
//   within 50 steps.)

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/solver/solid_shell_technology.h>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double size = 0.9, t = 0.02, h = 0.225;

  std::shared_ptr<const Material::Interface>
  material(const std::string &name, const std::string &values)
  {
    dealii::ParameterHandler prm;
    Material::declare_parameters(prm);
    prm.parse_input_from_string("subsection Material models\n subsection " + name + "\n" + values +
                                " end\nend\n");
    return Material::create(name, prm);
  }

  struct Result
  {
    double dt = 0, mass = 0, added = 0, momentum_error = 0, balance = 0, max_speed = 0;
  };

  Result
  run_plate(const MPI_Comm communicator, const bool mass_scaling, const unsigned int steps)
  {
    Solver::Body plate;
    plate.name = "plate";
    auto mesh  = std::make_shared<dealii::Triangulation<3>>();
    dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {4, 4, 1}, dealii::Point<3>(0, 0, 0),
                                                      dealii::Point<3>(size, size, t));
    plate.mesh       = mesh;
    plate.material   = material("j2 steel", "");
    Solver::SolidShellSettings shell;
    shell.mass_scaling = mass_scaling;
    plate.technology   = std::make_shared<Solver::SolidShellTechnology>(shell);
    plate.boundary_conditions.initial_velocity = dealii::Tensor<1, 3>({0., 0., 1.});
    plate.boundary_conditions.initial_velocity_region =
      Solver::NodeSelector("box -1 -1 0.01 2 2 1", "Initial velocity region");
    plate.boundary_conditions.gravity = dealii::Tensor<1, 3>({0., 0., -10.});
    Solver::ElementSettings settings;
    Solver::TimeSettings time;
    time.end_time = 1;
    Solver::ExplicitSolver solver(communicator, {plate}, {}, settings, time);
    solver.setup();

    const auto momentum = [&]() {
      const auto &v = solver.get_velocity();
      const auto &m = solver.get_mass();
      double      p = 0;
      for (unsigned int i = 2; i < v.locally_owned_size(); i += 3)
        p += m.local_element(i) * v.local_element(i);
      return dealii::Utilities::MPI::sum(p, communicator);
    };
    Result r;
    r.dt             = solver.get_time_step();
    r.mass           = solver.total_mass();
    r.added          = solver.added_mass();
    const double p0  = momentum();
    double       worst = 0;
    double impulse_time = 0; // Σ of the steps' Δt_mean: v += Δt_mean f / m
    for (unsigned int s = 0; s < steps; ++s)
      {
        const double dt_before = solver.get_time_step();
        solver.advance();
        impulse_time += 0.5 * (dt_before + solver.get_time_step());
        const double expected = p0 - 10 * r.mass * impulse_time;
        worst = std::max(worst, std::abs(momentum() - expected) / std::abs(p0));
      }
    r.momentum_error = worst;
    r.balance        = solver.energies().relative_error();
    double speed     = 0;
    const auto &v    = solver.get_velocity();
    for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
      speed = std::max(speed, std::abs(v.local_element(i)));
    r.max_speed = dealii::Utilities::MPI::max(speed, communicator);
    return r;
  }

  double
  ice_time_step(const MPI_Comm communicator)
  {
    Solver::Body ice;
    ice.name  = "ice";
    auto mesh = std::make_shared<dealii::Triangulation<3>>();
    dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {4, 4, 4}, dealii::Point<3>(0, 0, 1),
                                                      dealii::Point<3>(0.2, 0.2, 1.2));
    ice.mesh     = mesh;
    ice.material = material("linear elastic", "set Young's modulus = 9.5e9\nset Poisson's ratio = 0.3\n"
                                              "set Density = 900\n");
    Solver::ExplicitSolver solver(communicator, {ice}, {}, Solver::ElementSettings(),
                                  Solver::TimeSettings());
    solver.setup();
    return solver.get_time_step();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  const Result scaled   = run_plate(comm, true, 3000);
  const Result unscaled = run_plate(comm, false, 0);
  const double dt_ice   = ice_time_step(comm);
  if (root)
    {
      const double E = 2.1e11, nu = 0.3, rho = 7890;
      const double M    = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
      const double K    = E / (3 * (1 - 2 * nu));
      const double q    = 0.06, bulk = q + std::sqrt(1 + q * q);
      const double expected = 0.9 * h / std::sqrt(3 * K / rho) / bulk;
      check(testing::relatively_close(scaled.dt, expected, 1e-9),
            "mass-scaled stable step " + fmt(scaled.dt * 1e6, 5) +
              " us = 0.9 l/c_s/(C_l + sqrt(1 + C_l^2)) with the in-plane l = 225 mm");
      check(testing::relatively_close(unscaled.dt, 0.9 * t / std::sqrt(M / rho) / bulk, 1e-9),
            "without mass scaling " + fmt(unscaled.dt * 1e6, 5) + " us, set by the 20 mm thickness (" +
              fmt(scaled.dt / unscaled.dt, 4) + " times smaller)");
      check(scaled.dt >= dt_ice,
            "steel shell step " + fmt(scaled.dt * 1e6, 4) + " us >= ice step at 50 mm " +
              fmt(dt_ice * 1e6, 4) + " us");
      const double V = size * size * t;
      check(testing::relatively_close(scaled.mass, rho * V, 1e-12) &&
              testing::relatively_close(unscaled.mass, rho * V, 1e-12),
            "translational mass " + fmt(scaled.mass, 6) + " kg = rho V, with and without scaling");
      const double ratio = h / t;
      check(testing::relatively_close(scaled.added, 8 * rho * V * (ratio * ratio - 1) / 16, 1e-9),
            "added mass " + fmt(scaled.added, 6) + " kg (" + fmt(100 * scaled.added / scaled.mass, 5) +
              " % of the plate mass) on the thickness modes only");
      check(scaled.momentum_error < 1e-9,
            "momentum follows the impulse of gravity to 1e-9 in every step");
      check(std::abs(scaled.balance) < 1e-3 && scaled.max_speed < 3,
            "3000 steps at the mass-scaled step: stable (max speed " + fmt(scaled.max_speed, 3) +
              " m/s), energy balance " + fmt(scaled.balance, 2) + " (below 1e-3)");
    }
  return root ? testing::finish() : 0;
}
