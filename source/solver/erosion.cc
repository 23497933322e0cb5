// ExplicitSolver's erosion (doc/formulation.md, "Erosion"): small fragments,
// the removal of failed elements and the compaction of departed cells.

#include <deal.II/base/mpi.h>

#include <ice_impact/solver/cell_transfer.h>
#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/solver/fragments.h>

#include <algorithm>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    namespace
    {
      /**
       * This rank's share of the kinetic energy that the failed elements'
       * lumped mass takes with it, @p velocity_before_update the owned
       * entries of v^{n+½} (collective).
       */
      double
      eroding_kinetic_energy(const NodalState &nodal, const ElementArrays &elements,
                             const std::vector<double> &velocity_before_update)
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
    } // namespace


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


    void
    ExplicitSolver::remove_failed_elements()
    {
      fail_small_fragments();
      const double lumped_loss            = eroding_kinetic_energy(nodal, elements, velocity_before_update);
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
      contacts.setup(contact_view(), false);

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


    void
    ExplicitSolver::compact_departed_cells(const bool rebalance, ElementArrays previous,
                                           std::vector<int> previous_index)
    {
      const std::vector<VectorType *> fields = nodal_fields();
      const std::vector<double>       saved  = CellTransfer::values_by_vertex(mesh, fields);
      CellTransfer::drop_departed_cells(mesh);
      if (rebalance)
        {
          const CellRecord layout(previous.history_stride, previous.max_points, 3 * fields.size());
          const std::vector<std::vector<char>> records = CellTransfer::migrate(
            mesh, layout, previous, previous_index, saved, [this](const unsigned int part) { return part_weight(part); });
          distribute_and_build();
          previous.resize(0);
          previous_index.assign(mesh.triangulation.n_active_cells(), -1);
          CellTransfer::restore_from_records(
            mesh, layout, [&](const DistributedMesh::CellIterator &cell) { return records[cell->active_cell_index()].data(); },
            fields, previous, previous_index);
        }
      else
        {
          distribute_and_build();
          CellTransfer::restore_by_vertex(mesh, fields, saved);
        }
      build_elements(&previous, previous_index);
    }
  } // namespace Solver
} // namespace IceImpact
