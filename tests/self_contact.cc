// Eroding self-contact (doc/formulation.md, "Contact"): a 0.2 x 0.2 x 0.4 m
// elastic block cut through at mid-height by a layer of eroded elements
// ('Erosion/Initially eroded'), held at its top face and pushed from below
// by the rigid plate at 0.5 m/s. The lower piece rides on the plate until
// the 20 mm gap has closed; from then on only the 'single surface'
// interface can carry the load across the cut. Reference: equilibrium --
// averaged over the last 2 ms of quasi-static loading, the reaction at the
// held face equals the plate force within 5 %. Without the interface the
// pieces pass through each other and the held face carries nothing, which
// the second run shows. On 2 ranks the cut is the partition boundary; the
// serial run is the reference there: plate force within 1e-6 of its peak
// until the pieces touch, and its mean over the last 2 ms within 0.1 %.
// (Once the pieces touch, the run amplifies round-off: a change of the
// hourglass coefficient by 2e-13 of itself changes the number of nodes in
// self-contact by 1.6 % and the kinetic energy by 0.1 %, so that the order
// in which the ranks sum their forces is visible there at about 1e-5.)

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>

#include "serial_reference.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double speed = 0.5, gap = 0.02, end_time = gap / 0.5 + 0.004, window = 0.002;

  struct Result
  {
    double              plate_force = 0, reaction = 0; ///< means over the window [N]
    double              balance_error = 0;
    unsigned int        searches = 0;
    std::vector<double> force_history;
    /** Samples of force_history before the pieces touch. */
    unsigned int samples_before_touch = 0;
  };

  Result
  run(const MPI_Comm communicator, const std::string &interfaces)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(R"(
      set Mode = collision
      subsection Bodies
        subsection iceberg
          set Shape          = block
          set Material model = linear elastic
          subsection Shapes
            subsection block
              set Size         = 0.2, 0.2, 0.4
              set Origin       = -0.1, -0.1, 0
              set Element size = 0.02
            end
          end

          subsection Boundary conditions
            # Held top face: a driven layer at rest, so that its reaction is reported.
            set Driven nodes      = plane z 0.4
            set Driven velocity   = 0, 0, 0
            # The lower piece starts with the plate.
            set Initial velocity        = 0, 0, 0.5
            set Initial velocity region = box -1 -1 -1 1 1 0.1801
          end
        end
      end

      subsection Contact
        set Friction coefficient = 0
        subsection rigid plate
          set Point    = 0, 0, 0
          set Normal   = 0, 0, 1
          set Velocity = 0, 0, 0.5
        end
      end
      subsection Erosion
        # The cut: the layer of cells between z = 0.18 and 0.20 m.
        set Initially eroded = box -1 -1 0.181 1 1 0.199
      end
    )");
    prm.enter_subsection("Contact");
    prm.set("Interfaces", interfaces);
    prm.leave_subsection();
    prm.enter_subsection("Time");
    prm.set("End time", end_time);
    prm.leave_subsection();
    Collision::Run run;
    run.parse_parameters(prm);
    auto   solver = run.make_solver(communicator);
    Result r;
    unsigned int samples = 0;
    while (!solver->finished())
      {
        solver->advance();
        const double force = solver->contact_report(false).normal_force;
        if (solver->get_step() % 10 == 0)
          {
            r.force_history.push_back(force);
            if (solver->get_time() < gap / speed)
              r.samples_before_touch = r.force_history.size();
          }
        if (solver->get_time() < end_time - window)
          continue;
        r.plate_force += force;
        r.reaction += solver->driven_reaction()[2];
        ++samples;
      }
    r.plate_force /= samples;
    r.reaction /= samples;
    r.balance_error = solver->energies().relative_error();
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const Result       with    = run(MPI_COMM_WORLD, "rigid plate, single surface");
  const Result       without = run(MPI_COMM_WORLD, "rigid plate");
  if (rank == 0)
    {
      check(with.plate_force > 1e5,
            "the plate compresses the block after the gap has closed (mean force " +
              fmt(with.plate_force / 1e6, 3) + " MN)");
      check(testing::relatively_close(-with.reaction, with.plate_force, 0.05),
            "with self-contact: reaction at the held face " + fmt(-with.reaction / 1e6, 4) +
              " MN = plate force " + fmt(with.plate_force / 1e6, 4) + " MN within 5%");
      check(std::abs(with.balance_error) < 0.01, "energy balance closes within 1%");
      check(std::abs(without.reaction) < 0.01 * with.plate_force,
            "without self-contact the held face carries nothing (" +
              fmt(std::abs(without.reaction) / with.plate_force * 100, 2) + " % of the load)");
    }
  if (n_ranks > 1)
    if (const auto serial = testing::on_rank_zero_alone(
          [](const MPI_Comm alone) { return run(alone, "rigid plate, single surface"); }))
      {
        check(serial->samples_before_touch > 10 &&
                testing::worst_relative_to_peak(with.force_history, serial->force_history,
                                                serial->samples_before_touch) <= 1e-6,
              "1 and " + std::to_string(n_ranks) +
                " ranks: plate force history within 1e-6 of the peak until the pieces touch");
        check(testing::relatively_close(with.plate_force, serial->plate_force, 1e-3),
              "1 and " + std::to_string(n_ranks) +
                " ranks: mean plate force of the last 2 ms within 0.1 %");
      }
  return rank == 0 ? testing::finish() : 0;
}
