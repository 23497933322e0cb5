#pragma once

#include <deal.II/base/partitioner.h>

#include <ice_impact/solver/body.h>
#include <ice_impact/solver/distributed_mesh.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/element_sets.h>

#include <array>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Builds the element arrays from the owned cells that carry elements:
     * the cells sorted into element sets, each element's nodes in its
     * technology's vertex order, a new element's reference data and every
     * element's size-dependent scales. Setup, erosion, compaction and resume
     * all build through it; an element that existed before keeps its record.
     */
    class ElementBuilder
    {
    public:
      using CellIterator = typename dealii::DoFHandler<3>::active_cell_iterator;

      /** The nodes' local indices come from @p partitioner (the nodal vectors'). */
      ElementBuilder(const DistributedMesh &mesh, const std::vector<Body> &bodies, const std::vector<Part> &parts,
                     const dealii::Utilities::MPI::Partitioner &partitioner);

      /**
       * The owned cells with elements in their element order, and @p sets
       * for it: each part one contiguous range, its boundary elements first
       * (they add forces to ghost entries, which go to their owners while
       * the interior elements are computed). With @p junctions, each range
       * begins with the elements that share a node with another part, and
       * @p sets learn which parts meet (collective; solver/subcycling.h).
       */
      std::vector<CellIterator>
      cells_in_sets(ElementSets &sets, const bool junctions) const;

      /**
       * The elements of @p cells; data of cells that were elements before
       * come from @p previous, found through @p previous_index (active cell
       * index -> old element, or -1).
       */
      ElementArrays
      build(const std::vector<CellIterator> &cells, const ElementArrays *previous,
            const std::vector<int> &previous_index) const;

    private:
      /**
       * Per active cell: whether it shares a vertex with a cell of another
       * part; and per part, the parts it shares vertices with (a bit mask,
       * all bits for parts beyond 64), over all ranks (collective).
       */
      std::pair<std::vector<bool>, std::vector<std::uint64_t>>
      part_junctions() const;

      /** The element technology of the cell's body. */
      const ElementTechnology &
      technology_of(const CellIterator &cell) const;
      /** The local vector offsets of the cell's nodes, in the element's vertex @p order. */
      std::array<unsigned int, 8>
      element_nodes(const CellIterator &cell, const std::array<unsigned int, 8> &order,
                    std::vector<dealii::types::global_dof_index> &dofs) const;
      /** A new element's reference volume, density, thickness points and pair mass. */
      void
      initialize_element(ElementArrays &next, const unsigned int e, const CellIterator &cell, const double (&X)[8][3],
                         const std::array<unsigned int, 8> &order) const;
      /** The step factor of its held directions and the size-dependent failure scales of element @p e. */
      void
      set_element_scales(ElementArrays &next, const unsigned int e, const CellIterator &cell) const;

      const DistributedMesh &                    mesh;
      const std::vector<Body> &                  bodies;
      const std::vector<Part> &                  parts;
      const dealii::Utilities::MPI::Partitioner &partitioner;
    };
  } // namespace Solver
} // namespace IceImpact
