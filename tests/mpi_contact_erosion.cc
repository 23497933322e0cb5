// Rank-count independence (doc/running.md, "N ranks"): the spherical iceberg struck by the
// rigid plate, with elements eroding near the contact, run on all ranks of
// MPI_COMM_WORLD and again on one rank alone. Reference: the serial run --
// the contact-force histories must agree within 1e-6 (relative to the peak
// force) and the eroded-element counts exactly. On several ranks the
// erosion also rebalances the partition (with cell weights), so the
// element history must survive moving between ranks. Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>

#include "eroding_sphere.h"
#include "serial_reference.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  struct History
  {
    std::vector<double>       force;
    std::vector<unsigned int> eroded;
    unsigned int              moved_cells = 0; ///< change of this rank's cell count
  };

  History
  run(const MPI_Comm communicator)
  {
    // The shared eroding sphere with the plate alone; rebalanced after
    // every removal, so that history moves between ranks.
    const Collision::Run run = testing::eroding_sphere(R"(
      subsection Contact
        set Interfaces = rigid plate
      end
    )");
    auto               solver = run.make_solver(communicator);
    History            h;
    const auto owned = [&]() {
      unsigned int n = 0;
      for (const auto &cell : solver->get_dof_handler().active_cell_iterators())
        n += cell->is_locally_owned();
      return n;
    };
    const unsigned int owned_before = owned();
    while (solver->get_step() < 600)
      {
        solver->advance();
        if (solver->get_step() % 5 == 0)
          {
            h.force.push_back(solver->contact_report(false).normal_force);
            h.eroded.push_back(solver->n_eroded());
          }
      }
    const unsigned int owned_after = owned();
    h.moved_cells = dealii::Utilities::MPI::max(
      owned_after > owned_before ? owned_after - owned_before : owned_before - owned_after,
      communicator);
    return h;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const History parallel = run(MPI_COMM_WORLD);
  // The serial reference, on rank 0 only (its own communicator).
  if (const auto reference = testing::on_rank_zero_alone(run))
    {
      const History &serial = *reference;
      double         peak   = 0;
      for (const double f : serial.force)
        peak = std::max(peak, std::abs(f));
      const double worst = testing::worst_relative_to_peak(parallel.force, serial.force);
      check(peak > 0 && serial.eroded.back() > 0,
            "the reference run has contact (peak " + fmt(peak / 1e6, 3) + " MN) and erosion (" +
              std::to_string(serial.eroded.back()) + " elements)");
      check(worst <= 1e-6, "contact force history on " +
                             std::to_string(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD)) +
                             " rank(s) equals the serial one within 1e-6 of the peak");
      check(parallel.eroded == serial.eroded, "eroded-element counts identical at every sample");
      const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      check(n_ranks == 1 || parallel.moved_cells > 0,
            "after erosion the ranks were rebalanced (element history moved with its cells)");
      return testing::finish();
    }
  return 0;
}
