#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/solver/cell_partition.h>
#include <ice_impact/solver/distributed_mesh.h>

#include <algorithm>
#include <limits>
#include <numeric>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    DistributedMesh::DistributedMesh(const MPI_Comm communicator)
      : communicator(communicator)
      , triangulation(communicator)
      , dof_handler(triangulation)
    {
      fe.push_back(FESystem<3>(FE_Q<3>(1), 3));
      fe.push_back(FESystem<3>(FE_Nothing<3>(), 3));
    }


    DistributedMesh::~DistributedMesh()
    {
      dof_handler.clear();
    }


    void
    DistributedMesh::create(const std::vector<Body> &bodies, const std::function<double(unsigned int)> &part_weight,
                            const std::vector<unsigned int> &cells_per_rank)
    {
      std::vector<Point<3>>    vertices;
      std::vector<CellData<3>> cells;
      SubCellData              faces;
      unsigned int             first_part = 0;
      for (const Body &b : bodies)
        {
          auto [body_vertices, body_cells, body_faces] = GridTools::get_coarse_mesh_description(*b.mesh);
          const unsigned int offset = vertices.size();
          vertices.insert(vertices.end(), body_vertices.begin(), body_vertices.end());
          for (CellData<3> &cell : body_cells)
            {
              AssertThrow(cell.material_id < b.component_names.size(),
                          ExcMessage("body '" + b.name + "' has a cell of component " +
                                     std::to_string(cell.material_id) + " but only " +
                                     std::to_string(b.component_names.size()) + " components"));
              cell.material_id += first_part;
              for (unsigned int &v : cell.vertices)
                v += offset;
              cells.push_back(cell);
            }
          for (CellData<2> &quad : body_faces.boundary_quads)
            {
              for (unsigned int &v : quad.vertices)
                v += offset;
              faces.boundary_quads.push_back(quad);
            }
          for (CellData<1> &line : body_faces.boundary_lines)
            {
              for (unsigned int &v : line.vertices)
                v += offset;
              faces.boundary_lines.push_back(line);
            }
          first_part += b.component_names.size();
        }
      // The shapes' vertex lists need not be consistently oriented, which
      // deal.II's Debug library checks.
      GridTools::consistently_order_cells(cells);
      const BoundingBox<3> box(vertices);
      length_scale = box.get_boundary_points().first.distance(box.get_boundary_points().second);

      // Every rank builds the whole mesh once, keeps its own cells and
      // their ghosts, and drops the rest (solver/cell_partition.h).
      Triangulation<3> mesh;
      mesh.create_triangulation(vertices, cells, faces);
      vertices = {};
      cells    = {};
      faces    = SubCellData();
      cell_position = CellPartition::locality_order(mesh);
      const unsigned int n_restored = std::accumulate(cells_per_rank.begin(), cells_per_rank.end(), 0u);
      AssertThrow(cells_per_rank.empty() || n_restored == mesh.n_active_cells(),
                  ExcMessage("the partition to restore has " + std::to_string(n_restored) +
                             " cells but the mesh of the parameter file has " +
                             std::to_string(mesh.n_active_cells()) +
                             ": resume with the parameters of the run that wrote the checkpoint "
                             "(its parameters.prm)"));
      std::vector<unsigned int> counts = cells_per_rank;
      if (counts.empty())
        {
          std::vector<double> weights(mesh.n_active_cells());
          for (const auto &cell : mesh.active_cell_iterators())
            weights[cell_position[cell->active_cell_index()]] = part_weight(cell->material_id());
          counts = CellPartition::weighted_counts(weights, Utilities::MPI::n_mpi_processes(communicator));
        }
      CellPartition::create_distributed(mesh, cell_position, counts, triangulation);
    }


    std::pair<unsigned int, unsigned int>
    DistributedMesh::owned_positions() const
    {
      unsigned int first = std::numeric_limits<unsigned int>::max(), n = 0;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            first = std::min(first, position(cell));
            ++n;
          }
      return {first, n};
    }


    void
    DistributedMesh::distribute_dofs()
    {
      dof_handler.distribute_dofs(fe);
      DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant);
      const IndexSet &owned = dof_handler.locally_owned_dofs();
      std::vector<types::global_dof_index> dofs(fe[active_fe].n_dofs_per_cell());
      boundary_cell.assign(triangulation.n_active_cells(), 0);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->active_fe_index() == active_fe)
          {
            cell->get_dof_indices(dofs);
            for (const types::global_dof_index dof : dofs)
              if (!owned.is_element(dof))
                boundary_cell[cell->active_cell_index()] = 1;
          }
      reset_element_flags();
    }


    void
    DistributedMesh::reset_element_flags()
    {
      // The tables below change only when the ranks' cells do: the face
      // neighbours (for the exterior surface), and the boundary ids of the
      // faces touching each vertex, from every cell this rank sees (an owned
      // node's cells are all owned or ghost).
      face_neighbors = Contact::find_face_neighbors(dof_handler);
      vertex_boundary_ids.assign(triangulation.n_vertices(), {});
      for (const auto &cell : triangulation.active_cell_iterators())
        if (!cell->is_artificial())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              for (const unsigned int k : cell->face(f)->vertex_indices())
                vertex_boundary_ids[cell->face(f)->vertex_index(k)].insert(cell->face(f)->boundary_id());

      // deal.II keeps the FE indices of ghost cells current.
      has_element.assign(triangulation.n_active_cells(), 0);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          has_element[cell->active_cell_index()] = cell->active_fe_index() == active_fe;
    }


    void
    DistributedMesh::exchange_element_flags()
    {
      if (Utilities::MPI::n_mpi_processes(communicator) == 1)
        return;
      using Iterator = DoFHandler<3>::active_cell_iterator;
      GridTools::exchange_cell_data_to_ghosts<unsigned int, DoFHandler<3>>(
        dof_handler,
        [&](const Iterator &cell) -> std_cxx17::optional<unsigned int> {
          return static_cast<unsigned int>(has_element[cell->active_cell_index()]);
        },
        [&](const Iterator &cell, const unsigned int flag) {
          has_element[cell->active_cell_index()] = static_cast<char>(flag);
        });
    }
  } // namespace Solver
} // namespace IceImpact
