#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <functional>
#include <map>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * How the cells of the mesh, which is never refined, are divided among
     * the ranks (doc/formulation.md, "Mesh and partition"). Every cell has a
     * position in one locality-preserving order of the whole mesh, and every
     * rank owns a contiguous range of positions; the triangulation holds
     * only a rank's own cells and one layer of ghosts
     * (parallel::fullydistributed::Triangulation), so no rank stores the
     * whole mesh. A checkpoint stores the cells in this order, so any number
     * of ranks reads its part.
     */
    namespace CellPartition
    {
      /**
       * Position of each cell (by index) of @p mesh in the order p4est would
       * give its trees: a hierarchical ordering of the cells' vertex
       * connectivity (SparsityTools::reorder_hierarchical).
       */
      std::vector<unsigned int>
      locality_order(const dealii::Triangulation<3> &mesh);

      /**
       * The fully distributed triangulation of @p mesh in which rank r owns
       * the cells at positions [sum of counts before r, + counts[r]) of
       * @p position (collective; every rank passes the same mesh).
       */
      void
      create_distributed(dealii::Triangulation<3> &                      mesh,
                         const std::vector<unsigned int> &                position,
                         const std::vector<unsigned int> &                counts,
                         dealii::parallel::fullydistributed::Triangulation<3> &triangulation);

      /**
       * Cells per rank when the cells, given in position order with their
       * weights (all of them, on every rank), are cut as weighted_owners()
       * cuts them: each rank gets the same total weight within one cell's.
       */
      std::vector<unsigned int>
      weighted_counts(const std::vector<double> &weights_in_order, const unsigned int n_ranks);

      /**
       * New owners of this rank's cells, given in position order with their
       * weights (collective): a cell whose prefix sum of the weights over
       * all ranks, itself included, lies in (r W / P, (r + 1) W / P] goes
       * to rank r (W the total, P the ranks). With equal weights this is
       * p4est's even split: rank r gets positions [floor(r N / P),
       * floor((r + 1) N / P)).
       */
      std::vector<unsigned int>
      weighted_owners(const std::vector<double> &weights_in_order, const MPI_Comm communicator);

      /**
       * Move the owned cells to the ranks in @p new_owner (by active cell
       * index; owned cells only), each with its byte record from @p pack;
       * afterwards @p unpack receives every newly owned cell with its
       * record, to keep (collective). deal.II 9.4 does not carry attached cell data
       * through a repartition of this triangulation, hence the records
       * travel here, by coarse cell id. The new triangulation holds its
       * cells in the order of their ids, as one made from the whole mesh
       * by create_distributed() does, so that a run resumed with the same
       * owners computes in the same order, bit for bit.
       */
      void
      migrate(dealii::parallel::fullydistributed::Triangulation<3> &triangulation,
              const std::vector<unsigned int> &                     new_owner,
              const std::function<std::vector<char>(
                const dealii::Triangulation<3>::active_cell_iterator &)> &pack,
              const std::function<void(const dealii::Triangulation<3>::active_cell_iterator &,
                                       std::vector<char> &&)> &unpack);
    } // namespace CellPartition
  }   // namespace Solver
} // namespace IceImpact
