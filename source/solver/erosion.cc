// ExplicitSolver's erosion (doc/formulation.md, "Erosion"): small fragments,
// the removal of failed elements and the compaction of departed cells.

#include <deal.II/base/mpi.h>

#include <ice_impact/solver/cell_record.h>
#include <ice_impact/solver/explicit_solver.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_nothing.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/solver/fragments.h>

#include <malloc.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    void
    ExplicitSolver::fail_small_fragments()
    {
      if (time.fragment_size_limit == 0)
        return;
      std::vector<bool> candidate(elements.size(), false);
      for (const ElementSet &set : element_sets)
        if (set.deformable())
          for (unsigned int e = set.begin; e < set.end; ++e)
            candidate[e] = !elements.states[e].failed;
      VectorType count;
      count.reinit(nodal.mass);
      for (unsigned int e = 0; e < elements.size(); ++e)
        if (candidate[e])
          for (const unsigned int i : elements.nodes[e])
            count.local_element(i) += 1;
      count.compress(VectorOperation::add);
      count.update_ghost_values();
      VectorType held;
      held.reinit(nodal.mass);
      for (const auto &entry : loads.prescribed())
        held.local_element(entry.first - entry.first % 3) = 1;
      held.update_ghost_values();

      const std::vector<unsigned int> fragment =
        small_fragments(elements.nodes, candidate, count, held, time.fragment_size_limit);
      // As a failing element in the kernel: no stress from now on, its
      // internal and hourglass energy to the eroded internal energy.
      for (const ElementSet &set : element_sets)
        for (auto e = std::lower_bound(fragment.begin(), fragment.end(), set.begin);
             e != fragment.end() && *e < set.end; ++e)
          {
            Material::PointState &state = elements.states[*e];
            state.failed                = true;
            state.stress                = SymmetricTensor<2, 3>();
            const double internal = elements.internal_energy[*e] + elements.hourglass_energy[*e];
            energy.book_failed_element(set.part, internal, elements.hourglass_energy[*e]);
            elements.internal_energy[*e] = elements.hourglass_energy[*e] = 0;
            elements.plastic_energy[*e]  = 0;
          }
      erosion.book_fragment_failures(Utilities::MPI::sum(static_cast<unsigned int>(fragment.size()), communicator));
    }


    double
    ExplicitSolver::eroding_kinetic_energy() const
    {
      // The kinetic energy the eroding mass Δm takes (doc/formulation.md,
      // "Erosion"). A node that keeps mass m' = m − Δm runs the next update
      // with m', and the scheme's energy then changes by −½ Δm |v^{n+3/2}|²
      // plus the trapezoidal work of its forces, which its remaining
      // elements and contacts book. A node that loses all its mass takes its
      // whole kinetic term ½ m v^{n+½}·v^{n+3/2}: the second half of the
      // work of its last forces (contact, pressure) would be booked next
      // step, and it has none. The mass-scaled pair masses keep the
      // half-step measure.
      VectorType eroding_mass(nodal.mass);
      eroding_mass = 0;
      for (unsigned int e = 0; e < elements.size(); ++e)
        if (elements.states[e].failed)
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              eroding_mass.local_element(elements.nodes[e][I] + c) +=
                elements.density[e] * elements.reference_volume[e] / 8.;
      eroding_mass.compress(VectorOperation::add);
      double lumped_loss = 0;
      for (unsigned int i = 0; i < nodal.velocity.locally_owned_size(); ++i)
        {
          const double dm = eroding_mass.local_element(i), v = nodal.velocity.local_element(i);
          const bool   gone = dm >= (1. - 1e-12) * nodal.mass.local_element(i);
          lumped_loss += 0.5 * dm * v * (gone ? velocity_before_update[i] : v);
        }
      return lumped_loss;
    }


    void
    ExplicitSolver::remove_failed_elements()
    {
      fail_small_fragments();
      const double lumped_loss            = eroding_kinetic_energy();
      const double scaled_before = Utilities::MPI::sum(mass_scaling.kinetic_energy(nodal.velocity), communicator);
      const double kinetic_product_before = energy.global_kinetic(communicator);

      // The failed elements depart: their cells no longer carry elements.
      std::vector<int> previous_index(mesh.triangulation.n_active_cells(), -1);
      unsigned int     removed = 0;
      double           work    = 0; // of the remaining elements, by partition weight
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          const unsigned int c = element_cells[e]->active_cell_index();
          previous_index[c]    = e;
          if (elements.states[e].failed)
            {
              mesh.has_element[c] = 0;
              erosion.book_departed_element(elements.density[e] * elements.reference_volume[e]);
              ++removed;
            }
          else
            work += part_weight(element_cells[e]->material_id());
        }
      const unsigned int n_removed = Utilities::MPI::sum(removed, communicator);
      erosion.book_departures(n_removed);
      const unsigned int n_remaining = Utilities::MPI::sum<unsigned int>(elements.size() - removed, communicator);
      const bool         rebalance   = erosion.rebalance_due(work, communicator);
      ElementArrays previous = std::move(elements);
      element_cells.clear();

      // Switching cells to FE_Nothing costs a DoF redistribution (most of
      // a removal's cost); departed cells without it differ only in that
      // their nodes stay in the vectors, massless and at rest.
      if (erosion.compaction_due(n_remaining, rebalance))
        compact_departed_cells(rebalance, std::move(previous), std::move(previous_index));
      else
        {
          mesh.exchange_element_flags();
          build_elements(&previous, previous_index);
        }
      build_nodal_data();
      for (const auto &interface : interfaces)
        interface->setup(contact_view(), false);

      // Nodes left without elements are gone, and nodes keep their velocity
      // but lose the mass of their eroded neighbours: that mass's kinetic
      // energy is the eroded kinetic energy. The kinetic energy product
      // (recomputed next step) is carried over globally, as ownership may
      // have moved.
      const double kinetic_loss = Utilities::MPI::sum(lumped_loss, communicator) + scaled_before -
                                  Utilities::MPI::sum(mass_scaling.kinetic_energy(nodal.velocity), communicator);
      const bool   root         = Utilities::MPI::this_mpi_process(communicator) == 0;
      energy.book_eroded_kinetic(kinetic_loss, kinetic_product_before, root);
      erosion.book_removal(n_removed, Utilities::MPI::sum(element_sets.n_deformable(), communicator));
    }


    template <typename Action>
    void
    ExplicitSolver::for_each_nodal_value(const typename DoFHandler<3>::active_cell_iterator &cell,
                                         const std::vector<VectorType *> &                   fields,
                                         std::vector<types::global_dof_index> &              dofs,
                                         const Action &                                      action)
    {
      cell->get_dof_indices(dofs);
      for (const unsigned int v : cell->vertex_indices())
        for (unsigned int k = 0; k < fields.size(); ++k)
          for (unsigned int c = 0; c < 3; ++c)
            action(v, 3 * k + c, (*fields[k])(dofs[3 * v + c]));
    }


    void
    ExplicitSolver::compact_departed_cells(const bool       rebalance,
                                           ElementArrays    previous,
                                           std::vector<int> previous_index)
    {
      // Nodal values by vertex, for every node this rank stores.
      const std::vector<VectorType *>      fields   = nodal_fields();
      const unsigned int                   n_values = 3 * fields.size();
      std::vector<double>                  saved(mesh.triangulation.n_vertices() * n_values);
      std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (!cell->is_artificial() && cell->active_fe_index() == mesh.active_fe)
          for_each_nodal_value(cell, fields, dofs, [&](const unsigned int v, const unsigned int j, double &value) {
            saved[cell->vertex_index(v) * n_values + j] = value;
          });
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->active_fe_index() == mesh.active_fe &&
            !mesh.has_element[cell->active_cell_index()])
          cell->set_active_fe_index(mesh.eroded_fe);
      if (rebalance)
        migrate_cells(previous, previous_index, saved);
      else
        {
          distribute_and_build();
          for (const auto &cell : mesh.dof_handler.active_cell_iterators())
            if (!cell->is_artificial() && cell->active_fe_index() == mesh.active_fe)
              for_each_nodal_value(cell, fields, dofs, [&](const unsigned int v, const unsigned int j, double &value) {
                value = saved[cell->vertex_index(v) * n_values + j];
              });
        }
      build_elements(&previous, previous_index);
    }


    void
    ExplicitSolver::migrate_cells(ElementArrays &previous, std::vector<int> &previous_index,
                                  const std::vector<double> &saved)
    {
      // Rebalance: cells with elements weigh 1000 times their part's
      // weight, eroded ones 1, cut along the order of the partition.
      // Each cell carries one record: a flag, its element's entries and
      // its nodes' values.
      const std::vector<VectorType *>      fields     = nodal_fields();
      const unsigned int                   n_values   = 3 * fields.size();
      std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
      const auto                           is_element = [&](const unsigned int c) { return mesh.has_element[c] != 0; };
      const CellRecord   layout(previous.history_stride, previous.max_points, n_values);
      std::vector<std::tuple<unsigned int, unsigned int, double>> owned; // position, active cell index, weight
      for (const auto &cell : mesh.triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          owned.emplace_back(mesh.cell_position[cell->id().get_coarse_cell_id()], cell->active_cell_index(),
                             is_element(cell->active_cell_index()) ? 1000 * part_weight(cell->material_id()) : 1.);
      std::sort(owned.begin(), owned.end());
      std::vector<double> weights;
      for (const auto &[position, c, weight] : owned)
        weights.push_back(weight);
      const std::vector<unsigned int> owner_in_order = CellPartition::weighted_owners(weights, communicator);
      std::vector<unsigned int>       new_owner(mesh.triangulation.n_active_cells());
      for (unsigned int k = 0; k < owned.size(); ++k)
        new_owner[std::get<1>(owned[k])] = owner_in_order[k];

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
                std::memcpy(layout.nodal_values(bytes.data()) + v * n_values, &saved[cell->vertex_index(v) * n_values],
                            n_values * sizeof(double));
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
          cell->set_active_fe_index(CellRecord::kind(records[cell->active_cell_index()].data()) == CellRecord::element ?
                                      mesh.active_fe :
                                      mesh.eroded_fe);
      distribute_and_build();
      previous.resize(0);
      previous_index.assign(mesh.triangulation.n_active_cells(), -1);
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->active_fe_index() == mesh.active_fe)
          {
            const std::vector<char> &bytes = records[cell->active_cell_index()];
            const double *           nodal = layout.nodal_values(bytes.data());
            for_each_nodal_value(cell, fields, dofs, [&](const unsigned int v, const unsigned int j, double &value) {
              value = nodal[v * n_values + j];
            });
            const unsigned int e = previous.size();
            previous.resize(e + 1);
            previous.assign(e, layout.element_record(bytes.data()));
            previous_index[cell->active_cell_index()] = e;
          }
      // Ghost nodes of ghost cells come from their owners.
      for (VectorType *field : nodal_fields())
        field->update_ghost_values();
    }
  } // namespace Solver
} // namespace IceImpact
