// The failure measures averaged over a length (doc/ice_model.md,
// "Non-local failure"), on all ranks of MPI_COMM_WORLD: a 7 x 7 x 7 grid of
// 0.1 m cubes, distributed by p4est, its nodes numbered as the solver's
// (3 components per node, the element's nodes at component 0).
// References, independent of the implementation:
// - a uniform pressure is its own average, at the boundary too, and with
//   an eroded element among its neighbours (the average is normalised by
//   the volume that is there);
// - one element at -8 MPa among elements at 0: one pass is, per direction,
//   the kernel [1/4 1/2 1/4], so the element itself keeps 1/8 of its
//   pressure, a face neighbour gets 1/16, an edge neighbour 1/32, a corner
//   neighbour 1/64; two passes are [1/16 4/16 6/16 4/16 1/16] per direction;
// - the number of passes is round(2 l^2 / h^2): 1 for l = h / sqrt(2),
//   2 for l = h, 8 for l = 2 h;
// - the strain measure is averaged with the same kernel where the range
//   asks for it, and left as it is where it does not;
// - an element that fails between two averages drops out as one failed
//   from the start (uniform pressure again), and a rank that holds none of
//   the averaged elements still takes part in the exchanges.
// On 2 ranks the grid is split between them and the same values must come
// out: the passes cross the ranks through the nodal sums.

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/solver/nonlocal_average.h>

#include <cmath>

#include "tests.h"

using namespace dealii;
using namespace IceImpact::Solver;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double h = 0.1;

  struct Grid
  {
    explicit Grid(MPI_Comm communicator)
      : tria(communicator)
      , dofs(tria)
      , fe(FE_Q<3>(1), 3)
    {
      GridGenerator::subdivided_hyper_rectangle(tria, {7, 7, 7}, Point<3>(), Point<3>(0.7, 0.7, 0.7));
      dofs.distribute_dofs(fe);
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      layout.reinit(dofs.locally_owned_dofs(), relevant, communicator);
      std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          cells.push_back(cell);
      elements.history_stride = 0;
      elements.resize(cells.size());
      for (unsigned int e = 0; e < cells.size(); ++e)
        {
          cells[e]->get_dof_indices(indices);
          for (unsigned int I = 0; I < 8; ++I)
            elements.nodes[e][I] = layout.get_partitioner()->global_to_local(indices[3 * I]);
          elements.reference_volume[e] = h * h * h;
        }
    }

    /** The cell's integer position (i, j, k). */
    std::array<int, 3>
    position(const unsigned int e) const
    {
      std::array<int, 3> ijk;
      for (unsigned int d = 0; d < 3; ++d)
        ijk[d] = static_cast<int>(std::floor(cells[e]->center()[d] / h));
      return ijk;
    }

    /** Each element's own values, as the solver fills them in before the average. */
    void
    set(const unsigned int e, const double p, const double strain = 0.)
    {
      elements.nonlocal_pressure[e] = p;
      elements.nonlocal_strain[e]   = strain;
    }

    parallel::distributed::Triangulation<3>          tria;
    DoFHandler<3>                                    dofs;
    FESystem<3>                                      fe;
    NonlocalAverage::VectorType                     layout;
    std::vector<DoFHandler<3>::active_cell_iterator> cells;
    ElementArrays                                    elements;
  };

  /** The largest |value - reference(i, j, k)| over all ranks' active elements. */
  template <typename Reference>
  double
  largest_error(const Grid &grid, const std::vector<double> &values, const Reference &reference)
  {
    double error = 0;
    for (unsigned int e = 0; e < grid.cells.size(); ++e)
      if (!grid.elements.states[e].failed)
        error = std::max(error, std::abs(values[e] - reference(grid.position(e))));
    return Utilities::MPI::max(error, MPI_COMM_WORLD);
  }

  /** Per-direction weight of two cells @p offset apart after @p passes passes. */
  double
  weight(const int offset, const unsigned int passes)
  {
    static const double one[]{0.5, 0.25}, two[]{6. / 16, 4. / 16, 1. / 16};
    const int           a = std::abs(offset);
    if (passes == 1)
      return a < 2 ? one[a] : 0.;
    return a < 3 ? two[a] : 0.;
  }
} // namespace


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  Grid                             grid(MPI_COMM_WORLD);
  check(Utilities::MPI::sum(static_cast<unsigned int>(grid.cells.size()), MPI_COMM_WORLD) == 343,
        "343 elements in all");

  NonlocalAverage nonlocal;
  const auto       reinit = [&](const double length, const bool strain = false) {
    nonlocal.reinit({{0, static_cast<unsigned int>(grid.cells.size()), 0, length, strain}}, grid.elements,
                    grid.layout, MPI_COMM_WORLD);
    return nonlocal.passes_of(0);
  };
  check(reinit(h / std::sqrt(2.)) == 1 && reinit(h) == 2 && reinit(2 * h) == 8,
        "passes round(2 l^2/h^2): 1, 2, 8 for l = h/sqrt(2), h, 2h");
  NonlocalAverage off;
  off.reinit({{0, static_cast<unsigned int>(grid.cells.size()), 0, 0., true}}, grid.elements, grid.layout,
             MPI_COMM_WORLD);
  check(off.empty(), "l = 0 averages nothing");

  // A uniform pressure, one element (at the corner of the block, so that
  // its neighbours' averages are also normalised at the boundary) eroded.
  for (unsigned int e = 0; e < grid.cells.size(); ++e)
    {
      grid.set(e, -3e6, 0.02);
      grid.elements.states[e].failed = grid.position(e) == std::array<int, 3>{{0, 0, 1}};
    }
  reinit(2 * h, true);
  nonlocal.average(grid.elements);
  const double uniform_error =
    largest_error(grid, grid.elements.nonlocal_pressure, [](const std::array<int, 3> &) { return -3e6; });
  const double uniform_strain_error =
    largest_error(grid, grid.elements.nonlocal_strain, [](const std::array<int, 3> &) { return 0.02; });
  check(uniform_error < 1e-6 && uniform_strain_error < 1e-15,
        "uniform -3 MPa and strain 0.02, one element eroded: every average the same (errors " +
          fmt(uniform_error) + " Pa, " + fmt(uniform_strain_error) + ")");

  // An element that fails between two averages (no reinit between them)
  // leaves the average as one eroded from the start does: the uniform
  // pressure stays its own average, and the values are those of a new
  // reinit to the last bit.
  for (unsigned int e = 0; e < grid.cells.size(); ++e)
    grid.set(e, -3e6, 0.02);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    for (unsigned int e = 0; e < grid.cells.size(); ++e)
      if (grid.position(e) == std::array<int, 3>{{1, 0, 0}})
        grid.elements.states[e].failed = true;
  nonlocal.average(grid.elements);
  const std::vector<double> after_failure = grid.elements.nonlocal_pressure;
  const double              failed_error =
    largest_error(grid, after_failure, [](const std::array<int, 3> &) { return -3e6; });
  for (unsigned int e = 0; e < grid.cells.size(); ++e)
    grid.set(e, -3e6, 0.02);
  reinit(2 * h, true);
  nonlocal.average(grid.elements);
  bool same = true;
  for (unsigned int e = 0; e < grid.cells.size(); ++e)
    same = same && (grid.elements.states[e].failed || grid.elements.nonlocal_pressure[e] == after_failure[e]);
  same = Utilities::MPI::min(same ? 1u : 0u, MPI_COMM_WORLD) == 1;
  check(failed_error < 1e-6 && same,
        "a second element failing between two averages: every average still -3 MPa (error " + fmt(failed_error) +
          " Pa), bitwise those of a new reinit");

  // A rank with no element of the averaged body takes part in the passes'
  // exchanges all the same; the elements that are averaged keep a uniform
  // pressure as their own average.
  {
    const bool     first = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    const unsigned n     = first ? grid.cells.size() : 0;
    for (unsigned int e = 0; e < grid.cells.size(); ++e)
      {
        grid.elements.states[e].failed = false;
        grid.set(e, first ? -3e6 : 5e6, 0.02);
      }
    NonlocalAverage partial;
    partial.reinit({{0, n, 0, 2 * h, true}}, grid.elements, grid.layout, MPI_COMM_WORLD);
    partial.average(grid.elements);
    double error = 0;
    for (unsigned int e = 0; e < n; ++e)
      error = std::max(error, std::abs(grid.elements.nonlocal_pressure[e] + 3e6));
    error = Utilities::MPI::max(error, MPI_COMM_WORLD);
    check(error < 1e-6, "the body on the first rank only: its uniform pressure its own average (error " + fmt(error) +
                          " Pa)");
  }

  // One element at -8 MPa and strain 0.04 at the centre (3, 3, 3).
  const auto centre_only = [&] {
    for (unsigned int e = 0; e < grid.cells.size(); ++e)
      {
        grid.elements.states[e].failed = false;
        const bool centre              = grid.position(e) == std::array<int, 3>{{3, 3, 3}};
        grid.set(e, centre ? -8e6 : 0., centre ? 0.04 : 0.);
      }
  };
  for (const unsigned int passes : {1u, 2u})
    {
      centre_only();
      reinit(passes == 1 ? h / std::sqrt(2.) : h, true);
      nonlocal.average(grid.elements);
      const auto kernel = [&](const std::array<int, 3> &ijk) {
        return weight(ijk[0] - 3, passes) * weight(ijk[1] - 3, passes) * weight(ijk[2] - 3, passes);
      };
      const double error = largest_error(grid, grid.elements.nonlocal_pressure,
                                         [&](const std::array<int, 3> &ijk) { return -8e6 * kernel(ijk); });
      const double strain_error = largest_error(grid, grid.elements.nonlocal_strain,
                                                [&](const std::array<int, 3> &ijk) { return 0.04 * kernel(ijk); });
      check(error < 1e-6 && strain_error < 1e-15,
            std::to_string(passes) + " pass(es): every element's pressure and strain the tensor-product kernel's (centre " +
              fmt(-8e6 * kernel({{3, 3, 3}})) + " Pa, largest errors " + fmt(error) + " Pa, " + fmt(strain_error) + ")");
    }

  // A range that does not ask for the strain keeps each element's own.
  centre_only();
  reinit(h, false);
  nonlocal.average(grid.elements);
  const double kept_error = largest_error(grid, grid.elements.nonlocal_strain, [](const std::array<int, 3> &ijk) {
    return ijk == std::array<int, 3>{{3, 3, 3}} ? 0.04 : 0.;
  });
  check(kept_error == 0., "without the strain criterion the strain measures are left as they are");

  return testing::finish();
}
