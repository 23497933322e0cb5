#include <deal.II/base/mpi.h>

#include <ice_impact/solver/element_builder.h>
#include <ice_impact/solver/hexahedron.h>
#include <ice_impact/solver/stable_step_factor.h>

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <cmath>
#include <sstream>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    ElementBuilder::ElementBuilder(const DistributedMesh &mesh, const std::vector<Body> &bodies,
                                   const std::vector<Part> &parts, const Utilities::MPI::Partitioner &partitioner)
      : mesh(mesh)
      , bodies(bodies)
      , parts(parts)
      , partitioner(partitioner)
    {}


    ElementArrays
    ElementBuilder::build(const std::vector<CellIterator> &cells, const ElementArrays *previous,
                          const std::vector<int> &previous_index) const
    {
      ElementArrays next;
      // One stride for all: the longest history of the run's materials.
      next.history_stride = 0;
      for (const Body &b : bodies)
        next.history_stride = std::max<unsigned int>(next.history_stride, b.material->history_names().size());
      next.resize(cells.size());
      next.max_points = 0;
      for (const Body &b : bodies)
        next.max_points = std::max(next.max_points, b.technology->points_per_element());
      std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
      for (unsigned int e = 0; e < cells.size(); ++e)
        {
          double X[8][3];
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              X[I][c] = cells[e]->vertex(I)[c];
          // E.g. solid shells: ζ across the thickness.
          const std::array<unsigned int, 8> order = technology_of(cells[e]).vertex_order(X);
          next.nodes[e] = element_nodes(cells[e], order, dofs);
          const int old = previous ? previous_index[cells[e]->active_cell_index()] : -1;
          if (old >= 0)
            next.assign(e, previous->record(old));
          else
            initialize_element(next, e, cells[e], X, order);
          next.cell_index[e] = cells[e]->active_cell_index();
          set_element_scales(next, e, cells[e]);
        }
      return next;
    }


    const ElementTechnology &
    ElementBuilder::technology_of(const CellIterator &cell) const
    {
      return *bodies[parts[cell->material_id()].body].technology;
    }


    std::pair<std::vector<bool>, std::vector<std::uint64_t>>
    ElementBuilder::part_junctions() const
    {
      // The parts around each vertex, from the owned and ghost cells: a
      // ghost cell is what an owned cell's neighbour on another rank is.
      const auto bit = [](const unsigned int part) {
        return part < 64 ? std::uint64_t(1) << part : ~std::uint64_t(0);
      };
      std::vector<std::uint64_t> around(mesh.triangulation.n_vertices(), 0);
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (!cell->is_artificial() && mesh.has_element[cell->active_cell_index()])
          for (const unsigned int v : cell->vertex_indices())
            around[cell->vertex_index(v)] |= bit(cell->material_id());
      std::vector<bool>          junction(mesh.triangulation.n_active_cells(), false);
      std::vector<std::uint64_t> adjacent(parts.size(), 0);
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && mesh.has_element[cell->active_cell_index()])
          for (const unsigned int v : cell->vertex_indices())
            {
              const std::uint64_t here = around[cell->vertex_index(v)];
              if (here != bit(cell->material_id()))
                {
                  junction[cell->active_cell_index()] = true;
                  adjacent[cell->material_id()] |= here & ~bit(cell->material_id());
                }
            }
      std::vector<std::uint64_t> global(adjacent.size());
      const int ierr = MPI_Allreduce(adjacent.data(), global.data(), adjacent.size(), MPI_UINT64_T, MPI_BOR,
                                     mesh.triangulation.get_communicator());
      AssertThrowMPI(ierr);
      return {junction, global};
    }


    std::vector<ElementBuilder::CellIterator>
    ElementBuilder::cells_in_sets(ElementSets &sets, const bool junctions) const
    {
      std::vector<CellIterator> cells;
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && mesh.has_element[cell->active_cell_index()])
          cells.push_back(cell);
      std::vector<bool> junction(mesh.triangulation.n_active_cells(), false);
      sets.clear();
      if (junctions)
        {
          std::vector<std::uint64_t> adjacent;
          std::tie(junction, adjacent) = part_junctions();
          sets.set_adjacent_parts(adjacent);
        }
      // Each part (so each material) one contiguous range for the kernel.
      const auto key = [&](const auto &cell) {
        const unsigned int i = cell->active_cell_index();
        return std::make_tuple(!mesh.boundary_cell[i], cell->material_id(), !junction[i]);
      };
      std::stable_sort(cells.begin(), cells.end(), [&](const auto &a, const auto &b) { return key(a) < key(b); });
      for (unsigned int e = 0; e < cells.size(); ++e)
        {
          const unsigned int part = cells[e]->material_id();
          const unsigned int i    = cells[e]->active_cell_index();
          const Body &       body = bodies[parts[part].body];
          sets.append(e, part, parts[part].body, *body.technology, *body.material, mesh.boundary_cell[i], junction[i]);
        }
      return cells;
    }


    std::array<unsigned int, 8>
    ElementBuilder::element_nodes(const CellIterator &cell, const std::array<unsigned int, 8> &order,
                                  std::vector<types::global_dof_index> &dofs) const
    {
      cell->get_dof_indices(dofs);
      std::array<unsigned int, 8> nodes;
      for (unsigned int I = 0; I < 8; ++I)
        {
          const unsigned int first = partitioner.global_to_local(dofs[3 * order[I]]);
          // The kernel relies on a node's 3 components being adjacent.
          AssertThrow(partitioner.global_to_local(dofs[3 * order[I] + 1]) == first + 1 &&
                        partitioner.global_to_local(dofs[3 * order[I] + 2]) == first + 2,
                      ExcMessage("node components are not stored contiguously"));
          nodes[I] = first;
        }
      return nodes;
    }


    void
    ElementBuilder::initialize_element(ElementArrays &next, const unsigned int e, const CellIterator &cell,
                                       const double (&X)[8][3], const std::array<unsigned int, 8> &order) const
    {
      double a[8][3], g[8][3];
      Hexahedron::to_modes(X, a);
      next.reference_volume[e] = Hexahedron::volume_gradient(a, g);
      next.density[e]          = bodies[parts[cell->material_id()].body].material->density();
      next.hourglass[e].fill(0.);
      const ElementTechnology &technology = technology_of(cell);
      if (technology.points_per_element() > 0)
        next.add_points(e, technology.points_per_element());
      double Xl[8][3];
      for (unsigned int I = 0; I < 8; ++I)
        for (unsigned int c = 0; c < 3; ++c)
          Xl[I][c] = X[order[I]][c];
      next.pair_mass[e] = technology.pair_mass(Xl, next.density[e]);
      next.internal_energy[e] = next.hourglass_energy[e] = next.bulk_viscosity[e] = 0;
      if (!(next.reference_volume[e] > 0))
        {
          std::ostringstream where;
          where << cell->center();
          AssertThrow(false, ExcMessage("the mesh has an inverted or degenerate cell at (" + where.str() + ")"));
        }
    }


    void
    ElementBuilder::set_element_scales(ElementArrays &next, const unsigned int e, const CellIterator &cell) const
    {
      // Held directions from the current neighbours (they change with
      // erosion, so for old elements too; doc/formulation.md, "Stable
      // time step of poorly connected elements").
      next.step_factor[e]          = 1.;
      next.fade_rate[e]            = 0.;
      next.softening_strain[e]     = 0.;
      next.failure_strain_scale[e] = 1.;
      if (!technology_of(cell).regularises_failure())
        return;
      const Material::Interface &material = *bodies[parts[cell->material_id()].body].material;
      const double               size     = std::cbrt(next.reference_volume[e]);
      // A crack crosses the element, of size h_e = V^(1/3), in
      // h_e / v_c (doc/ice_model.md, "Tensile failure at crack speed").
      if (material.crack_speed() > 0)
        next.fade_rate[e] = material.crack_speed() / size;
      // The crack band's softening strain 2 G_f / (σ_t h_e)
      // (doc/ice_model.md, "Crack band").
      if (material.fracture_energy() > 0)
        next.softening_strain[e] = 2. * material.fracture_energy() / (material.tensile_strength() * size);
      // ε_eq h_e / h_ref > ε_f: the failure displacement of an
      // element of size h_ref (doc/ice_model.md, "Size-regularised
      // strain criterion").
      if (material.failure_regularisation_size() > 0)
        next.failure_strain_scale[e] = size / material.failure_regularisation_size();
      std::array<Support, 3> support;
      for (unsigned int d = 0; d < 3; ++d)
        {
          unsigned int held = 0;
          for (const unsigned int f : {2 * d, 2 * d + 1})
            {
              const int neighbor = mesh.face_neighbors[cell->active_cell_index()][f];
              held += neighbor >= 0 && mesh.has_element[neighbor];
            }
          support[d] = held == 0 ? Support::free : held == 1 ? Support::one_side : Support::both_sides;
        }
      if (material.p_wave_modulus() > 0)
        next.step_factor[e] = stable_step_factor(support, material.lame_lambda() / material.p_wave_modulus());
    }
  } // namespace Solver
} // namespace IceImpact
