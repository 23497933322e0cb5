#pragma once

#include <ice_impact/solver/cell_record.h>
#include <ice_impact/solver/distributed_mesh.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/nodal_state.h>

#include <functional>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The state of cells across a change of the DoFs or of their owners
     * (doc/formulation.md, "Erosion"): compaction, which takes the DoFs of
     * departed cells; migration, which moves cells to new owners; and a
     * resume, which reads them from a checkpoint. Migration and the
     * checkpoint carry each cell as one CellRecord, and both restore it with
     * restore_from_records().
     */
    namespace CellTransfer
    {
      /**
       * Copies of @p fields whose ghost entries hold the owners' values
       * (collective). Only the owned entries of the solver's vectors are
       * current: ghost entries hold whatever the last exchange, assembly or
       * restore left there, so a transfer that read them would carry a
       * value that depends on the run's history, not its state (a contact
       * force of the resume's time, say, where the uninterrupted run has 0).
       */
      std::vector<VectorType>
      with_owners_ghosts(const std::vector<VectorType *> &fields);

      /**
       * The values of @p fields at the vertices of every cell with DoFs this
       * rank sees, by vertex: the owners' values (collective).
       */
      std::vector<double>
      values_by_vertex(const DistributedMesh &mesh, const std::vector<VectorType *> &fields);

      /** The inverse of values_by_vertex(), on the DoFs distributed since. */
      void
      restore_by_vertex(const DistributedMesh &mesh, const std::vector<VectorType *> &fields,
                        const std::vector<double> &saved);

      /** The owned cells that no longer carry an element lose their DoFs at the next distribution. */
      void
      drop_departed_cells(DistributedMesh &mesh);

      /**
       * Move the owned cells to the ranks of a cut along the order of the
       * partition by @p weight (of each cell with an element; 1 for the
       * others), each with its record: its element from @p previous (found by
       * @p previous_index) and the nodal values @p saved by vertex. Sets the
       * FE indices of the cells this rank then owns and returns their records
       * by active cell index. Collective; the DoFs are to be distributed next.
       */
      std::vector<std::vector<char>>
      migrate(DistributedMesh &mesh, const CellRecord &layout, const ElementArrays &previous,
              const std::vector<int> &previous_index, const std::vector<double> &saved,
              const std::function<double(unsigned int part)> &weight);

      /**
       * The values of @p fields at the vertices of @p cell into @p values,
       * in the order of CellRecord::nodal_values() (@p dofs is scratch).
       */
      void
      write_nodal_values(const DistributedMesh::CellIterator &cell, const std::vector<VectorType *> &fields,
                         std::vector<dealii::types::global_dof_index> &dofs, double *values);

      /**
       * After the DoFs are distributed: the nodal values of every owned cell
       * whose record @p record_of gives is not empty, into @p fields (then
       * their ghosts from the owners), and the elements of those that have
       * one appended to @p elements, with @p element_index (active cell
       * index -> element) set for them.
       */
      void
      restore_from_records(const DistributedMesh &mesh, const CellRecord &layout,
                           const std::function<const char *(const DistributedMesh::CellIterator &)> &record_of,
                           const std::vector<VectorType *> &fields, ElementArrays &elements,
                           std::vector<int> &element_index);
    } // namespace CellTransfer
  } // namespace Solver
} // namespace IceImpact
