// The division of the cells among the ranks (doc/formulation.md, "Mesh and
// partition"), on all ranks of MPI_COMM_WORLD. References: deal.II's p4est
// triangulation of the same mesh (its tree order and its even partition),
// the analytic cut of a two-weight partition (distributed and from all
// weights on every rank), and the serial mesh itself
// (every cell a rank keeps, and every record it receives in a migration,
// must be the cell of the same id there). Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/solver/cell_partition.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "tests.h"

using namespace dealii;
using namespace IceImpact::Solver;
using testing::check;

namespace
{
  void
  make_mesh(Triangulation<3> &mesh)
  {
    // 195 cells: an odd count, so that an even split must choose which
    // rank gets the extra cell as p4est does.
    GridGenerator::subdivided_hyper_rectangle(mesh, {13, 5, 3}, Point<3>(), Point<3>(1.3, 0.5, 0.3));
  }

  /** Owned cells, as (position, active cell index), in position order. */
  std::vector<std::pair<unsigned int, unsigned int>>
  owned_in_order(const Triangulation<3> &tria, const std::vector<unsigned int> &position)
  {
    std::vector<std::pair<unsigned int, unsigned int>> owned;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        owned.emplace_back(position[cell->id().get_coarse_cell_id()], cell->active_cell_index());
    std::sort(owned.begin(), owned.end());
    return owned;
  }

  /** Whether the owned positions are one contiguous range starting at @p first. */
  bool
  contiguous_from(const std::vector<std::pair<unsigned int, unsigned int>> &owned,
                  const unsigned int                                        first)
  {
    for (unsigned int k = 0; k < owned.size(); ++k)
      if (owned[k].first != first + k)
        return false;
    return true;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm    = MPI_COMM_WORLD;
  const unsigned int               rank    = Utilities::MPI::this_mpi_process(comm);
  const unsigned int               n_ranks = Utilities::MPI::n_mpi_processes(comm);
  const auto all = [&](const bool ok) { return Utilities::MPI::min(ok ? 1 : 0, comm) == 1; };
  const auto log = [&](const bool ok, const std::string &what) {
    const bool everywhere = all(ok);
    if (rank == 0)
      check(everywhere, what);
  };

  Triangulation<3> mesh;
  make_mesh(mesh);
  const unsigned int n_cells = mesh.n_active_cells();

  // 1. The order and the even split are p4est's.
  const std::vector<unsigned int> position = CellPartition::locality_order(mesh);
  {
    parallel::distributed::Triangulation<3> forest(comm);
    make_mesh(forest);
    const auto &tree_of = forest.get_coarse_cell_to_p4est_tree_permutation();
    log(std::equal(position.begin(), position.end(), tree_of.begin(), tree_of.end()),
        "the locality order is p4est's tree order of the same mesh");
    unsigned int owned = 0;
    for (const auto &cell : forest.active_cell_iterators())
      owned += cell->is_locally_owned();
    log(CellPartition::weighted_counts(std::vector<double>(n_cells, 1.), n_ranks)[rank] == owned,
        "the cut of equal weights gives each rank as many cells as p4est's even split");
  }
  std::vector<unsigned int> sorted = position;
  std::sort(sorted.begin(), sorted.end());
  std::vector<unsigned int> identity(n_cells);
  std::iota(identity.begin(), identity.end(), 0u);
  log(sorted == identity, "the locality order is a permutation of the cells");

  // 2. The distributed mesh: own range of the order, nothing more than the
  //    ghost layer besides, the same cells as the serial mesh.
  const std::vector<unsigned int> counts =
    CellPartition::weighted_counts(std::vector<double>(n_cells, 1.), n_ranks);
  const unsigned int first = std::accumulate(counts.begin(), counts.begin() + rank, 0u);
  parallel::fullydistributed::Triangulation<3> tria(comm);
  CellPartition::create_distributed(mesh, position, counts, tria);
  auto owned = owned_in_order(tria, position);
  log(owned.size() == counts[rank] && contiguous_from(owned, first),
      "each rank owns its contiguous range of the order");
  log(tria.n_global_active_cells() == n_cells, "the ranks together own every cell once");
  log(n_ranks == 1 || tria.n_active_cells() < n_cells,
      "no rank stores the whole mesh (owned and ghost cells only)");
  bool same_cells = true;
  for (const auto &cell : tria.active_cell_iterators())
    if (!cell->is_artificial())
      {
        const auto serial = mesh.begin_active(0);
        const auto twin   = std::next(serial, cell->id().get_coarse_cell_id());
        for (const unsigned int v : cell->vertex_indices())
          same_cells = same_cells && cell->vertex(v).distance(twin->vertex(v)) == 0;
      }
  log(same_cells, "every cell a rank stores is the serial mesh's cell of the same id");

  // 3. A weighted cut: the first half of the order weighs 1000, the rest 1.
  //    A cell goes to rank r if its prefix sum, itself included, lies in
  //    (r W / P, (r + 1) W / P], in closed form for the two halves.
  const unsigned int heavy = n_cells / 2;
  std::vector<double> weights;
  for (const auto &[p, c] : owned)
    weights.push_back(p < heavy ? 1000 : 1);
  const std::vector<unsigned int> new_owner_in_order = CellPartition::weighted_owners(weights, comm);
  const double total = 1000. * heavy + (n_cells - heavy);
  bool         cut_ok = true;
  for (unsigned int k = 0; k < owned.size(); ++k)
    {
      const unsigned int p = owned[k].first;
      // prefix sum through cell p
      const double through = p < heavy ? 1000. * (p + 1) : 1000. * heavy + (p + 1 - heavy);
      const unsigned int expected = std::ceil(through * n_ranks / total) - 1;
      cut_ok = cut_ok && new_owner_in_order[k] == expected;
    }
  log(cut_ok, "the weighted cut is where the prefix sum passes multiples of total / ranks");

  // 4. Migration to the weighted owners: every record arrives at the new
  //    owner of its cell, with its cell.
  std::vector<unsigned int> new_owner(tria.n_active_cells());
  for (unsigned int k = 0; k < owned.size(); ++k)
    new_owner[owned[k].second] = new_owner_in_order[k];
  std::vector<unsigned int> going_to(n_ranks, 0);
  for (const unsigned int o : new_owner_in_order)
    ++going_to[o];
  MPI_Allreduce(MPI_IN_PLACE, going_to.data(), n_ranks, MPI_UNSIGNED, MPI_SUM, comm);
  unsigned int               received = 0;
  bool                       records_ok = true;
  CellPartition::migrate(
    tria, new_owner,
    [&](const Triangulation<3>::active_cell_iterator &cell) {
      std::vector<char> bytes(sizeof(types::coarse_cell_id) + 3 * sizeof(double));
      const types::coarse_cell_id id = cell->id().get_coarse_cell_id();
      std::memcpy(bytes.data(), &id, sizeof(id));
      for (unsigned int d = 0; d < 3; ++d)
        std::memcpy(&bytes[sizeof(id) + d * sizeof(double)], &cell->center()[d], sizeof(double));
      return bytes;
    },
    [&](const Triangulation<3>::active_cell_iterator &cell, const std::vector<char> &bytes) {
      ++received;
      types::coarse_cell_id id;
      std::memcpy(&id, bytes.data(), sizeof(id));
      Point<3> center;
      for (unsigned int d = 0; d < 3; ++d)
        std::memcpy(&center[d], &bytes[sizeof(id) + d * sizeof(double)], sizeof(double));
      records_ok = records_ok && id == cell->id().get_coarse_cell_id() &&
                   center.distance(cell->center()) == 0;
    });
  owned = owned_in_order(tria, position);
  const unsigned int new_first = std::accumulate(going_to.begin(), going_to.begin() + rank, 0u);
  log(received == going_to[rank] && owned.size() == going_to[rank] &&
        contiguous_from(owned, new_first),
      "after the migration each rank owns the cells given to it, still a contiguous range");
  log(records_ok, "every record arrived with its own cell");
  // On 2 ranks rank 0 keeps the cells whose prefix sum is at most W / 2:
  // floor(W / 2000) cells of the heavy half.
  if (n_ranks == 2)
    log(rank != 0 || owned.size() == std::floor(total / 2 / 1000),
        "on 2 ranks rank 0 owns floor(W / 2000) cells, the analytic cut");
  log(tria.n_global_active_cells() == n_cells, "no cell lost or duplicated");

  // 5. The same cut from all the weights on every rank (the initial
  //    partition by element cost) gives each rank as many cells.
  std::vector<double> all_weights(n_cells);
  for (unsigned int p = 0; p < n_cells; ++p)
    all_weights[p] = p < heavy ? 1000 : 1;
  log(CellPartition::weighted_counts(all_weights, n_ranks) == going_to,
      "the cut of all weights on each rank gives the counts of the distributed cut");

  return rank == 0 ? testing::finish() : 0;
}
