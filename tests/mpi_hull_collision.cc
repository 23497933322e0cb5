// Rank-count independence with a deformable hull (doc/running.md, "On N MPI
// ranks"): the prism striking the FPSO collision window of solid shells
// (tests/prism_window.h), run on all ranks
// of MPI_COMM_WORLD and again on one rank alone. On 2 ranks the partition
// gives one rank only ice, so it has no solid shell and no thickness fibre
// to scale: the selective mass scaling must still take part in every ghost
// exchange, or the run hangs. That partition is by cell count ('Partition
// weight = 1'); with the default weight the ranks get equal work instead:
// their sums of cell weights (4 per solid shell, 1 per hexahedron) differ
// from the mean by less than one cell's weight, while their cell counts
// differ, and the hull lies on both ranks, with groups of mass-scaled
// fibres across them. Both cuts are run. Reference: the serial run -- every energy of
// the time history (the totals, each contact interface's, each component's
// internal and plastic energy) within 1e-5 of the external work. Also: the
// hull is loaded (its internal energy is more than 1 % of the external
// work) and the energy balance closes within 1 %. Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <memory>

#include "eroding_sphere.h"
#include "prism_window.h"
#include "serial_reference.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  /** The fewest hull cells a rank owned in the last run. */
  unsigned int fewest_hull_cells = 0;

  /** The collision window's solver, set up, with @p extra parameters. */
  std::unique_ptr<Solver::ExplicitSolver>
  make_solver(const MPI_Comm communicator, const std::string &extra)
  {
    return testing::prism_window("mpi_hull_collision_output", extra).make_solver(communicator);
  }

  /** This rank's owned cells of the ice and of the hull (parts >= 1). */
  std::pair<unsigned int, unsigned int>
  owned_cells(const Solver::ExplicitSolver &solver)
  {
    unsigned int ice = 0, hull = 0;
    for (const auto &cell : solver.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        ++(cell->material_id() >= 1 ? hull : ice);
    return {ice, hull};
  }

  /** Partitioned by weight (4 per solid shell): equal work, unequal counts. */
  void
  check_weighted_partition(const MPI_Comm communicator)
  {
    const auto         solver   = make_solver(communicator, "");
    const auto [ice, hull]      = owned_cells(*solver);
    const double       work     = ice + 4. * hull;
    const double       mean     = dealii::Utilities::MPI::sum(work, communicator) /
                                  dealii::Utilities::MPI::n_mpi_processes(communicator);
    const double       off_most = dealii::Utilities::MPI::max(std::abs(work - mean), communicator);
    const unsigned int cells    = ice + hull;
    const bool         counts_differ =
      dealii::Utilities::MPI::max(cells, communicator) > dealii::Utilities::MPI::min(cells, communicator) + 1;
    if (dealii::Utilities::MPI::this_mpi_process(communicator) == 0)
      {
        check(off_most < 4, "with the default partition weight every rank's work (1 per hexahedron, "
                            "4 per solid shell) is the mean within one cell's weight");
        check(dealii::Utilities::MPI::n_mpi_processes(communicator) == 1 || counts_differ,
              "on several ranks the ranks' cell counts differ (the cut is by work, not count)");
      }
  }

  /** 400 steps with the shells' 'Partition weight' @p weight; a time-history row every 10. */
  std::vector<std::vector<double>>
  run(const MPI_Comm communicator, const std::string &weight)
  {
    auto solver = make_solver(communicator, R"(
      subsection Element
        subsection Solid shell
          set Partition weight = )" + weight + R"(
        end
      end
    )");
    fewest_hull_cells = dealii::Utilities::MPI::min(owned_cells(*solver).second, communicator);
    std::vector<std::vector<double>> history;
    while (solver->get_step() < 400)
      {
        solver->advance();
        if (solver->get_step() % 10 == 0)
          history.push_back(testing::time_history_row(*solver));
      }
    return history;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank     = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  check_weighted_partition(MPI_COMM_WORLD);
  const unsigned int n_ranks  = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  // Cut by count, one rank holds only ice; cut by work (the default), the
  // hull lies on both ranks, and so do groups of mass-scaled fibres.
  const auto by_count = run(MPI_COMM_WORLD, "1");
  if (rank == 0)
    check(n_ranks == 1 || fewest_hull_cells == 0,
          "cut by cell count, on several ranks one rank owns no cell of the hull (so no solid shell)");
  const auto by_work = n_ranks == 1 ? by_count : run(MPI_COMM_WORLD, "4");
  if (rank == 0)
    check(n_ranks == 1 || fewest_hull_cells > 0, "cut by work, every rank owns cells of the hull");
  const auto reference =
    testing::on_rank_zero_alone([](const MPI_Comm alone) { return run(alone, "4"); });
  if (!reference)
    return 0;
  const auto &serial = *reference;

  // Columns: 6 normal force, 15 external work, 18 balance error; then per
  // interface (energy, nodes), then per part (internal, plastic, eroded):
  // part 0 the ice, parts 1-5 the hull's components.
  const auto  &last       = serial.back();
  const unsigned int parts_begin = last.size() - 6 * 3;
  double hull_internal = 0;
  for (unsigned int p = 1; p < 6; ++p)
    hull_internal += last[parts_begin + 3 * p];
  check(last[15] > 0 && hull_internal > 0.01 * last[15],
        "the prism loads the hull (hull internal energy " + fmt(hull_internal, 2) + " J)");
  check(std::abs(last[18]) < 0.01, "the energy balance closes within 1 %");
  // Frictional contact and the onset of plasticity amplify round-off (the
  // ranks sum in another order): the energies are compared on the scale of
  // the run's energy, the external work.
  const unsigned int interfaces_begin = 21;
  std::vector<unsigned int> energy_columns = {9, 10, 11, 12, 13, 14, 15};
  for (unsigned int j = interfaces_begin; j < parts_begin; j += 2)
    energy_columns.push_back(j);
  for (unsigned int j = parts_begin; j < last.size(); ++j)
    energy_columns.push_back(j);
  for (const auto &[parallel, cut] : {std::pair(&by_count, "cells cut by count"),
                                      std::pair(&by_work, "cells cut by work")})
    {
      double worst = serial.size() == parallel->size() ? 0 : 1e300;
      for (unsigned int i = 0; i < serial.size() && i < parallel->size(); ++i)
        for (const unsigned int j : energy_columns)
          worst = std::max(worst, std::abs(serial[i][j] - (*parallel)[i][j]) / last[15]);
      check(worst <= 1e-5, std::string(cut) + ", every energy on " + std::to_string(n_ranks) +
                             " rank(s) (kinetic, elastic, plastic, contact, hourglass, external, "
                             "each interface's and component's) equals the serial one within 1e-5 "
                             "of the external work");
    }
  return testing::finish();
}
