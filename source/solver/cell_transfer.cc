#include <ice_impact/solver/cell_partition.h>
#include <ice_impact/solver/cell_transfer.h>

#include <algorithm>
#include <cstring>
#include <tuple>

namespace IceImpact
{
  namespace Solver
  {
    namespace CellTransfer
    {
      using namespace dealii;

      namespace
      {
        /**
         * @p action(vertex, value index, value) on every value of @p fields
         * at the vertices of @p cell: value 3 k + c of a vertex is component
         * c of field k, as in CellRecord::nodal_values().
         */
        template <typename Action>
        void
        for_each_nodal_value(const DistributedMesh::CellIterator &cell, const std::vector<VectorType *> &fields,
                             std::vector<types::global_dof_index> &dofs, const Action &action)
        {
          cell->get_dof_indices(dofs);
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int k = 0; k < fields.size(); ++k)
              for (unsigned int c = 0; c < 3; ++c)
                action(v, 3 * k + c, (*fields[k])(dofs[3 * v + c]));
        }
      } // namespace


      std::vector<VectorType>
      with_owners_ghosts(const std::vector<VectorType *> &fields)
      {
        std::vector<VectorType> copies;
        copies.reserve(fields.size());
        for (const VectorType *field : fields)
          {
            copies.emplace_back(*field); // copies the owned entries only
            copies.back().update_ghost_values();
          }
        return copies;
      }


      std::vector<double>
      values_by_vertex(const DistributedMesh &mesh, const std::vector<VectorType *> &solver_fields)
      {
        std::vector<VectorType>   copies = with_owners_ghosts(solver_fields);
        std::vector<VectorType *> fields;
        for (VectorType &copy : copies)
          fields.push_back(&copy);
        const unsigned int                   n_values = 3 * fields.size();
        std::vector<double>                  saved(mesh.triangulation.n_vertices() * n_values);
        std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
        for (const auto &cell : mesh.dof_handler.active_cell_iterators())
          if (!cell->is_artificial() && cell->active_fe_index() == mesh.active_fe)
            for_each_nodal_value(cell, fields, dofs, [&](const unsigned int v, const unsigned int j, double &value) {
              saved[cell->vertex_index(v) * n_values + j] = value;
            });
        return saved;
      }


      void
      restore_by_vertex(const DistributedMesh &mesh, const std::vector<VectorType *> &fields,
                        const std::vector<double> &saved)
      {
        const unsigned int                   n_values = 3 * fields.size();
        std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
        for (const auto &cell : mesh.dof_handler.active_cell_iterators())
          if (!cell->is_artificial() && cell->active_fe_index() == mesh.active_fe)
            for_each_nodal_value(cell, fields, dofs, [&](const unsigned int v, const unsigned int j, double &value) {
              value = saved[cell->vertex_index(v) * n_values + j];
            });
      }


      void
      write_nodal_values(const DistributedMesh::CellIterator &cell, const std::vector<VectorType *> &fields,
                         std::vector<types::global_dof_index> &dofs, double *values)
      {
        const unsigned int n_values = 3 * fields.size();
        for_each_nodal_value(cell, fields, dofs, [&](const unsigned int v, const unsigned int j, const double value) {
          values[v * n_values + j] = value;
        });
      }


      void
      drop_departed_cells(DistributedMesh &mesh)
      {
        for (const auto &cell : mesh.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned() && cell->active_fe_index() == mesh.active_fe &&
              !mesh.has_element[cell->active_cell_index()])
            cell->set_active_fe_index(mesh.eroded_fe);
      }


      std::vector<std::vector<char>>
      migrate(DistributedMesh &mesh, const CellRecord &layout, const ElementArrays &previous,
              const std::vector<int> &previous_index, const std::vector<double> &saved,
              const std::function<double(unsigned int part)> &weight)
      {
        // Cells with elements weigh 1000 times their part's weight, the
        // others 1: the cut balances the elements, not the eroded cells.
        const auto is_element = [&](const unsigned int c) { return mesh.has_element[c] != 0; };
        std::vector<std::tuple<unsigned int, unsigned int, double>> owned; // position, active cell index, weight
        for (const auto &cell : mesh.triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            owned.emplace_back(mesh.position(cell), cell->active_cell_index(),
                               is_element(cell->active_cell_index()) ? 1000 * weight(cell->material_id()) : 1.);
        std::sort(owned.begin(), owned.end());
        std::vector<double> weights;
        for (const auto &[position, c, w] : owned)
          weights.push_back(w);
        const std::vector<unsigned int> owner_in_order = CellPartition::weighted_owners(weights, mesh.communicator);
        std::vector<unsigned int>       new_owner(mesh.triangulation.n_active_cells());
        for (unsigned int k = 0; k < owned.size(); ++k)
          new_owner[std::get<1>(owned[k])] = owner_in_order[k];

        const unsigned int             n_values = layout.values_per_vertex();
        std::vector<std::vector<char>> records;
        CellPartition::migrate(
          mesh.triangulation, new_owner,
          [&](const Triangulation<3>::active_cell_iterator &cell) {
            std::vector<char>  bytes(layout.size(), 0);
            const unsigned int c = cell->active_cell_index();
            if (is_element(c))
              {
                const ElementArrays::Record element = previous.record(previous_index[c]);
                layout.write(bytes.data(), CellRecord::element, &element);
                for (unsigned int v = 0; v < 8; ++v)
                  std::memcpy(layout.nodal_values(bytes.data()) + v * n_values,
                              &saved[cell->vertex_index(v) * n_values], n_values * sizeof(double));
              }
            return bytes;
          },
          [&](const Triangulation<3>::active_cell_iterator &cell, std::vector<char> &&bytes) {
            if (records.empty())
              records.resize(mesh.triangulation.n_active_cells());
            records[cell->active_cell_index()] = std::move(bytes);
          });
        for (const auto &cell : mesh.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            cell->set_active_fe_index(CellRecord::kind(records[cell->active_cell_index()].data()) ==
                                          CellRecord::element ?
                                        mesh.active_fe :
                                        mesh.eroded_fe);
        return records;
      }


      void
      restore_from_records(const DistributedMesh &mesh, const CellRecord &layout,
                           const std::function<const char *(const DistributedMesh::CellIterator &)> &record_of,
                           const std::vector<VectorType *> &fields, ElementArrays &elements,
                           std::vector<int> &element_index)
      {
        std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
        const unsigned int                   n_values = 3 * fields.size();
        for (const auto &cell : mesh.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned() && CellRecord::kind(record_of(cell)) != CellRecord::empty)
            {
              const char *  record = record_of(cell);
              const double *values = layout.nodal_values(record);
              for_each_nodal_value(cell, fields, dofs, [&](const unsigned int v, const unsigned int j, double &value) {
                value = values[v * n_values + j];
              });
              if (CellRecord::kind(record) != CellRecord::element)
                continue;
              const unsigned int e = elements.size();
              elements.resize(e + 1);
              elements.assign(e, layout.element_record(record));
              element_index[cell->active_cell_index()] = e;
            }
        // Entries of ghost nodes were written from this rank's cells; the
        // owners' values are the ones that count.
        for (VectorType *field : fields)
          field->update_ghost_values();
      }
    } // namespace CellTransfer
  } // namespace Solver
} // namespace IceImpact
