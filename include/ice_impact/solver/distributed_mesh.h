#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/hp/fe_collection.h>

#include <ice_impact/contact/exterior_surface.h>
#include <ice_impact/solver/body.h>

#include <mpi.h>

#include <functional>
#include <set>
#include <utility>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The one mesh of all bodies, distributed over the ranks, with its DoFs
     * and which of its cells carry an element (doc/formulation.md,
     * "Erosion"). Each rank holds its own cells and one layer of ghosts,
     * never the whole mesh. A cell's FE index is active_fe while it carries
     * an element and eroded_fe once compaction has taken its DoFs; a failed
     * cell that still has its DoFs ("departed") has active_fe but no
     * element, which has_element records.
     */
    class DistributedMesh
    {
    public:
      /** The finite elements of the collection: FE_Q(1)^3 and FE_Nothing^3. */
      static constexpr unsigned int active_fe = 0, eroded_fe = 1;

      using CellIterator = typename dealii::DoFHandler<3>::active_cell_iterator;

      explicit DistributedMesh(const MPI_Comm communicator);
      ~DistributedMesh();

      /**
       * The cells of @p bodies in one mesh, tagged by part (the bodies'
       * components in order); vertices are not merged, so bodies that touch
       * meet only through contact. Rank r owns @p cells_per_rank[r] cells
       * of the locality order, or if empty a range of equal total
       * @p part_weight (solver/cell_partition.h). Sets length_scale.
       */
      void
      create(const std::vector<Body> &bodies, const std::function<double(unsigned int)> &part_weight,
             const std::vector<unsigned int> &cells_per_rank = {});

      /** DoFs of the current FE indices, locally_relevant and boundary_cell, then reset_element_flags(). */
      void
      distribute_dofs();

      /**
       * has_element from the FE indices; face_neighbors and
       * vertex_boundary_ids of the cells this rank sees (after
       * distribute_dofs()).
       */
      void
      reset_element_flags();

      /** Send the owners' has_element of each cell to the ranks that see it as a ghost (collective). */
      void
      exchange_element_flags();

      /** The position of @p cell (of the triangulation or the DoFHandler) in the order of the partition. */
      template <typename CellIteratorType>
      unsigned int
      position(const CellIteratorType &cell) const
      {
        return cell_position[cell->id().get_coarse_cell_id()];
      }

      /** This rank's cells are the positions [first, first + n) of the partition's order: {first, n}. */
      std::pair<unsigned int, unsigned int>
      owned_positions() const;

      MPI_Comm                                             communicator;
      dealii::parallel::fullydistributed::Triangulation<3> triangulation;
      /** Position of each cell (coarse cell id) in the order of the partition. */
      std::vector<unsigned int>   cell_position;
      dealii::hp::FECollection<3> fe;
      dealii::DoFHandler<3>       dof_handler;
      dealii::IndexSet            locally_relevant;
      /** Diagonal of the bodies' bounding box: the scale of geometric tolerances. */
      double length_scale = 1;

      /** Whether each active cell (active cell index; owned and ghost) carries an element: FE_Q and not departed. */
      std::vector<char> has_element;
      /**
       * Whether each locally owned cell (active cell index) has a node owned
       * by another rank; set with the DoFs, which departures leave alone.
       */
      std::vector<char> boundary_cell;
      /** Face neighbours of the cells this rank sees (for the exterior surface). */
      Contact::FaceNeighbors face_neighbors;
      /** Boundary ids of the faces at each vertex of the cells this rank sees. */
      std::vector<std::set<dealii::types::boundary_id>> vertex_boundary_ids;
    };
  } // namespace Solver
} // namespace IceImpact
