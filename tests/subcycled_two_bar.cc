// Multi-rate time stepping across contact (doc/formulation.md, "Multi-rate
// time stepping"): the head-on impact of two_bar_unequal (a 0.5 m bar at
// v0 on a 1 m bar at rest, ν = 0, 'two surface' contact), with the short
// bar meshed 4.4 times finer along its axis, so that it sets the step and
// the long bar could step every 4th; with contact interfaces the rate is
// capped at 2 ('Subcycling largest ratio'), which this checks. Contact
// acts every step on both bars. Reference: the single-rate run of the same
// meshes (whose thin cells already move the contact time 7 % off
// 2 L_s / c for the kinematic contact without bulk viscosity), and the
// conservation laws.
// Checks, for the kinematic contact and the penalty contact with 'Penalty
// release = no push', each with bulk viscosity off and on: the long bar at
// rate 2; momentum exact between the bars;
// the contact time at half force within 2 % and the bars' velocities
// within 1 % of v0 of the single-rate run's; the energy balance within
// 0.5 % (measured 0.08-0.11 %; at rate 4 it was 1.4-6 %). On 2 ranks the
// reference is the serial run.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/solver/explicit_solver.h>

#include <cmath>
#include <utility>
#include <vector>

#include "contact_interfaces.h"
#include "elastic_material.h"
#include "serial_reference.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double L_s = 0.5, L_l = 1, a = 0.1, h = 0.05, gap = 1e-4, v0 = 1;
  constexpr double E = 9.5e9, rho = 900;
  constexpr unsigned int n_short = 44; ///< cells along the short bar: 4.4 per long-bar cell

  struct Result
  {
    std::string         rates;
    std::vector<double> force; ///< on the long bar, each step
    std::vector<double> time;
    double contact_start = -1, contact_end = -1, v_short = 0, v_long = 0, momentum0 = 0, momentum = 0;
    double balance_error = 0;
  };

  Result
  run(const MPI_Comm communicator, const std::string &method, const bool bulk_viscosity, const bool subcycling)
  {
    const bool               no_push = method == "penalty (no push)";
    const auto interfaces = testing::contact_interfaces(R"(
      subsection Contact
        set Interfaces = two surface
        set Friction coefficient = 0
        subsection two surface
          set Bodies = short, long
          set Method = )" + std::string(no_push ? "penalty\n set Penalty release = no push" : method) + R"(
        end
      end
    )");
    std::vector<Solver::Body> bodies(2);
    const double              x0[2] = {0, L_s + gap}, length[2] = {L_s, L_l};
    for (unsigned int k = 0; k < 2; ++k)
      {
        bodies[k].name = k == 0 ? "short" : "long";
        auto mesh      = std::make_shared<dealii::Triangulation<3>>();
        const unsigned int n = k == 0 ? n_short : static_cast<unsigned int>(std::lround(L_l / h));
        dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {n, 2, 2}, dealii::Point<3>(x0[k], 0, 0),
                                                          dealii::Point<3>(x0[k] + length[k], a, a));
        bodies[k].mesh     = mesh;
        bodies[k].material = testing::linear_elastic(E, 0, rho);
      }
    bodies[0].boundary_conditions.initial_velocity = dealii::Tensor<1, 3>({v0, 0., 0.});
    Solver::ElementSettings element;
    element.bulk_viscosity = bulk_viscosity;
    Solver::TimeSettings time;
    const double         c = std::sqrt(E / rho);
    time.end_time          = gap / v0 + 3 * L_s / c;
    time.subcycling        = subcycling;
    Solver::ExplicitSolver solver(communicator, bodies, interfaces, element, time);
    solver.setup();

    Result r;
    r.rates     = solver.subcycling_description();
    r.momentum0 = solver.body_motions()[0].momentum[0];
    while (!solver.finished() || solver.get_step() % 4 != 0)
      {
        solver.advance();
        const auto &X     = solver.get_reference_position();
        const auto &f     = solver.get_interface_force(0);
        double      force = 0;
        for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
          if (X.local_element(i) < L_s + gap / 2)
            force -= f.local_element(i);
        r.force.push_back(dealii::Utilities::MPI::sum(force, communicator));
        r.time.push_back(solver.get_time());
      }
    // The pulse's width at half the impedance formula's force.
    const double plateau = 0.5 * rho * c * a * a * v0;
    for (unsigned int k = 1; k < r.force.size(); ++k)
      {
        const double f0 = r.force[k - 1] - plateau / 2, f1 = r.force[k] - plateau / 2;
        const double t  = r.time[k - 1] + (r.time[k] - r.time[k - 1]) * f0 / (f0 - f1);
        if (f0 < 0 && f1 >= 0 && r.contact_start < 0)
          r.contact_start = t;
        if (f0 >= 0 && f1 < 0)
          r.contact_end = t;
      }
    const auto motion = solver.body_motions();
    r.v_short         = motion[0].momentum[0] / motion[0].mass;
    r.v_long          = motion[1].momentum[0] / motion[1].mass;
    r.momentum        = motion[0].momentum[0] + motion[1].momentum[0];
    r.balance_error   = solver.energies().relative_error();
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const double       c       = std::sqrt(E / rho);
  for (const auto &[method, viscosity] : std::vector<std::pair<std::string, bool>>{
         {"kinematic", false}, {"kinematic", true}, {"penalty (no push)", false}, {"penalty (no push)", true}})
    {
      const Result      single = run(MPI_COMM_WORLD, method, viscosity, false);
      const Result      r      = run(MPI_COMM_WORLD, method, viscosity, true);
      const std::string what   = method + (viscosity ? ", bulk viscosity" : ", no bulk viscosity");
      if (rank == 0)
        {
          check(r.rates == "'long' every 2 steps", what + ": subcycling " + r.rates);
          check(std::abs(r.momentum - r.momentum0) <= 1e-9 * r.momentum0, what + ": momentum exact");
          const double duration = r.contact_end - r.contact_start;
          const double single_duration = single.contact_end - single.contact_start;
          check(testing::relatively_close(duration, single_duration, 0.02),
                what + ": contact lasts " + fmt(duration * 1e6, 3) + " us at half force, single rate " +
                  fmt(single_duration * 1e6, 3) + " us, 2 L_s/c = " + fmt(2 * L_s / c * 1e6, 3) + " us (within 2 %)");
          check(std::abs(r.v_short - single.v_short) <= 0.01 * v0 && std::abs(r.v_long - single.v_long) <= 0.01 * v0,
                what + ": short bar " + fmt(r.v_short, 2) + " m/s, long bar " + fmt(r.v_long, 3) +
                  " m/s (single rate " + fmt(single.v_short, 2) + ", " + fmt(single.v_long, 3) +
                  "; theory 0, 0.5; within 1 % of v0)");
          check(std::abs(r.balance_error) <= 5e-3,
                what + ": energy balance within 0.5 % (" + fmt(100 * r.balance_error, 1) + " %)");
        }
      if (n_ranks > 1)
        if (const auto serial =
              testing::on_rank_zero_alone([&](const MPI_Comm comm) { return run(comm, method, viscosity, true); }))
          check(testing::worst_relative_to_peak(r.force, serial->force) <= 1e-6,
                what + ": 1 and " + std::to_string(n_ranks) + " ranks: contact force history within 1e-6 of its peak");
    }
  return rank == 0 ? testing::finish() : 0;
}
