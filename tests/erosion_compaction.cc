// Erosion batching (doc/formulation.md, "Erosion"): failed elements leave
// the model every 'Removal interval' steps, while the switch of their cells
// to FE_Nothing with the DoF redistribution ("compaction") waits until
// 'Compaction fraction' of the elements has departed. Reference: the same
// run compacting at every removal (fraction 0, the redistribution after
// every batch) -- every time-history column (energies, contact force and
// areas, per interface and per part) must agree to round-off (1e-9 of the
// column's peak) with the run that never compacts (fraction 1e9), and both
// erode the same elements. Also: the lazy run keeps its DoFs, the eager one
// has fewer at the end, and the energy account of both closes to 1 %.
// Repartitioning is off, so that on 2 ranks compaction is not forced by
// rebalancing.

#include <deal.II/base/mpi.h>

#include <cmath>

#include "eroding_sphere.h"
#include "tests.h"

using namespace IceImpact;
using testing::fmt;

namespace
{
  constexpr unsigned int last_step = 500;

  std::vector<std::vector<double>>
  run(const std::string &compaction_fraction, unsigned int &dofs_at_start, unsigned int &dofs_at_end,
      double &energy_error)
  {
    const Collision::Run scenario = testing::eroding_sphere(R"(
      subsection Erosion
        set Repartition         = false
        set Compaction fraction = )" + compaction_fraction + R"(
      end
    )");
    auto solver   = scenario.make_solver(MPI_COMM_WORLD);
    dofs_at_start = solver->get_displacement().size();
    std::vector<std::vector<double>> history;
    while (solver->get_step() < last_step)
      {
        solver->advance();
        if (solver->get_step() % 5 == 0)
          history.push_back(testing::time_history_row(*solver));
      }
    dofs_at_end  = solver->get_displacement().size();
    energy_error = std::abs(solver->energies().relative_error());
    return history;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root  = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const auto check = [&](const bool ok, const std::string &what) {
    if (root)
      testing::check(ok, what);
  };

  unsigned int eager_start, eager_end, lazy_start, lazy_end;
  double       eager_error, lazy_error;
  const auto   eager = run("0", eager_start, eager_end, eager_error);
  const auto   lazy  = run("1e9", lazy_start, lazy_end, lazy_error);

  const unsigned int eroded = eager.back()[19];
  check(eroded > 0 && eroded == lazy.back()[19],
        "both runs erode the same number of elements (" + std::to_string(eroded) + ")");
  check(eager_end < eager_start && lazy_end == lazy_start,
        "compaction at every removal redistributes the DoFs (" + std::to_string(eager_start) + " -> " +
          std::to_string(eager_end) + "); without compaction they stay (" + std::to_string(lazy_end) + ")");

  const double worst = testing::worst_column_difference(eager, lazy);
  check(worst <= 1e-9, "every time-history column agrees to round-off (" +
                         std::string(worst <= 1e-9 ? "within 1e-9" : "worst " + fmt(worst, 2)) +
                         " of the column's peak)");
  check(eager_error <= 0.01 && lazy_error <= 0.01,
        "energy account closes: " + fmt(100 * eager_error, 2) + " % and " + fmt(100 * lazy_error, 2) +
          " % of the external work");
  if (root)
    return testing::finish();
  return 0;
}
