// Coulomb friction of the two-surface contact (doc/formulation.md,
// "Contact"): an elastic 0.1 m cube (body "block", 4 elements a side) slides
// at 1 m/s over a larger elastic plate (body "plate", 25 mm cells, fixed at
// its bottom face) under gravity, μ = 0.15. Reference: a rigid block sliding on
// a rigid floor decelerates at μ g, whatever its mass and contact area.
// The block's nodes are offset from the plate's by a third of a cell, so
// that no two coincide and both cross face edges of the other during the
// slide. Before the depth continuity of doc/formulation.md ("Sliding
// across face edges"), a plate node near the block's edge whose gap to the
// block's bottom face came within round-off of zero (it does at every
// bounce) was pushed out through the block's side face, a millimetre deep,
// by a full penalty spring: the block decelerated at 11.9 m/s², not 15,
// and lifted by 48 µm.
//
// g = 100 m/s² instead of 9.81 keeps the run short: the block stops after
// v0 / (μ g) = 67 ms instead of 0.68 s (10^4 instead of 10^5 steps); μ g
// scales with it, and the bodies' compression under the weight (ρ g a / E
// ~ 1e-6) stays far below anything that would make them behave otherwise.
//
// Checks, after 5 ms of settling (the block starts resting on the plate,
// with the initial velocity of its body):
// - the slope of a least-squares line through the horizontal velocity of
//   the block's centre of mass over 5 ... 55 ms is -μ g within 3 %;
// - the friction dissipation of the interface over that window equals the
//   block's kinetic energy lost within 3 % (the plate hardly moves);
// - the block neither lifts off nor sinks: its centre of mass stays within
//   5 µm (1/5000 of an element) of its height after settling. Penalty
//   contact has no damping, so the block keeps bouncing by about its drop
//   height; a contact that catches lifted it by 48 µm here;
// - the global energy balance, gravity's work included, closes within 1e-3.
// On 2 ranks the partition boundary runs through the plate under the block;
// the figures are those of the serial run.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/contact/node_to_surface.h>
#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double a = 0.1, v0 = 1, g = 100, mu = 0.15;
  constexpr double settle = 0.005, window_end = 0.055;

  /** The plate (25 mm cells) below z = 0 and the block on it, offset by a third of a cell. */
  std::shared_ptr<dealii::Triangulation<3>>
  box(const bool block)
  {
    auto         mesh  = std::make_shared<dealii::Triangulation<3>>();
    const double shift = 0.025 / 3;
    if (block)
      dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {4, 4, 4},
                                                        dealii::Point<3>(0.1 + shift, 0.05 + shift, 0),
                                                        dealii::Point<3>(0.2 + shift, 0.15 + shift, a));
    else
      dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {16, 8, 2}, dealii::Point<3>(0, 0, -0.05),
                                                        dealii::Point<3>(0.4, 0.2, 0));
    return mesh;
  }

  struct Result
  {
    double deceleration = 0;  ///< -slope of the fitted v_x(t) [m/s²]
    double kinetic_lost = 0, friction = 0; ///< over the window [J]
    double drift = 0;         ///< largest |z - z_settled| of the centre of mass [m]
    double balance_error = 0;
  };

  /** Whether each owned node (local index of component 0) belongs to the block (body 1). */
  std::vector<bool>
  block_nodes(const Solver::ExplicitSolver &solver)
  {
    const auto &                                 partitioner = *solver.get_displacement().get_partitioner();
    std::vector<bool>                            mask(solver.get_displacement().locally_owned_size(), false);
    std::vector<dealii::types::global_dof_index> dofs(24);
    for (const auto &cell : solver.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned() && solver.get_parts()[cell->material_id()].body == 1)
        {
          cell->get_dof_indices(dofs);
          for (const auto dof : dofs)
            if (partitioner.in_local_range(dof))
              mask[partitioner.global_to_local(dof)] = true;
        }
    return mask;
  }

  /** Mass, momentum and first moment (z) of the block, all ranks. */
  struct BlockState
  {
    double mass = 0, px = 0, pz = 0, mz = 0;

    BlockState(const Solver::ExplicitSolver &solver, const std::vector<bool> &is_block)
    {
      const auto &X = solver.get_reference_position();
      const auto &u = solver.get_displacement();
      const auto &v = solver.get_velocity();
      const auto &m = solver.get_mass();
      double      local[4] = {0, 0, 0, 0};
      for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
        if (is_block[i])
          {
            local[0] += m.local_element(i);
            local[1] += m.local_element(i) * v.local_element(i);
            local[2] += m.local_element(i) * v.local_element(i + 2);
            local[3] += m.local_element(i) * (X.local_element(i + 2) + u.local_element(i + 2));
          }
      dealii::Utilities::MPI::sum(local, solver.get_communicator(), local);
      mass = local[0], px = local[1], pz = local[2], mz = local[3];
    }
  };

  std::unique_ptr<Solver::ExplicitSolver>
  make_solver(const MPI_Comm communicator)
  {
    dealii::ParameterHandler prm;
    Material::declare_parameters(prm);
    Contact::declare_parameters(prm);
    prm.parse_input_from_string(R"(
      subsection Material models
        subsection linear elastic
          set Young's modulus = 9.5e9
          set Poisson's ratio = 0.3
          set Density         = 900
        end
      end
      subsection Contact
        set Interfaces           = two surface
        set Friction coefficient = 0.15
        subsection two surface
          set Bodies = plate, block
        end
      end
    )");
    std::vector<Solver::Body> bodies(2);
    for (unsigned int b = 0; b < 2; ++b)
      {
        bodies[b].name                         = b == 0 ? "plate" : "block";
        bodies[b].mesh                         = box(b == 1);
        bodies[b].material                     = Material::create("linear elastic", prm);
        bodies[b].boundary_conditions.gravity = dealii::Tensor<1, 3>({0., 0., -g});
      }
    bodies[0].boundary_conditions.fixed = Solver::NodeSelector("plane z -0.05", "Fixed nodes");
    bodies[1].boundary_conditions.initial_velocity = dealii::Tensor<1, 3>({v0, 0., 0.});
    std::vector<std::shared_ptr<Contact::Interface>> interfaces;
    for (auto &i : Contact::create_interfaces(prm))
      interfaces.push_back(std::move(i));
    Solver::TimeSettings time;
    time.end_time = window_end;
    auto solver   = std::make_unique<Solver::ExplicitSolver>(communicator, bodies, interfaces,
                                                           Solver::ElementSettings(), time);
    solver->setup();
    return solver;
  }

  Result
  run(const MPI_Comm communicator)
  {
    const auto solver = make_solver(communicator);
    const auto &interface =
      dynamic_cast<const Contact::NodeToSurfaceInterface &>(*solver->get_contact_interfaces()[0]);
    while (solver->get_time() < settle)
      solver->advance();
    const std::vector<bool> is_block = block_nodes(*solver);
    const BlockState        settled(*solver, is_block);
    const double     z_settled = settled.mz / settled.mass, friction_settled = interface.friction_dissipation();

    // Least squares v_x = c + slope t over the window.
    Result result;
    double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
    double v_first = 0, v_last = 0;
    while (!solver->finished())
      {
        solver->advance();
        const BlockState block(*solver, is_block);
        const double     t = solver->get_time(), v = block.px / block.mass;
        v_first = n == 0 ? v : v_first;
        v_last  = v;
        n += 1, st += t, sv += v, stt += t * t, stv += t * v;
        result.drift = std::max(result.drift, std::abs(block.mz / block.mass - z_settled));
      }
    result.deceleration  = -(n * stv - st * sv) / (n * stt - st * st);
    result.kinetic_lost  = 0.5 * settled.mass * (v_first * v_first - v_last * v_last);
    result.friction      = interface.friction_dissipation() - friction_settled;
    result.balance_error = solver->energies().relative_error();
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const Result r = run(MPI_COMM_WORLD);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      const double reference = mu * g;
      check(testing::relatively_close(r.deceleration, reference, 0.03),
            "deceleration " + fmt(r.deceleration, 4) + " m/s^2, mu g = " + fmt(reference, 3) +
              " m/s^2 (within 3%)");
      check(testing::relatively_close(r.friction, r.kinetic_lost, 0.03),
            "friction dissipation " + fmt(r.friction, 3) + " J = kinetic energy lost " +
              fmt(r.kinetic_lost, 3) + " J (within 3%)");
      check(r.drift < 5e-6, "centre of mass stays within 5 um of its height after settling (" +
                              fmt(r.drift * 1e6, 1) + " um)");
      check(std::abs(r.balance_error) < 1e-3, "energy balance closes within 1e-3");
    }
  return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0 ? testing::finish() : 0;
}
