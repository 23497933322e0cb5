#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/surface_distance.h>
#include <ice_impact/solver/body_overlap.h>
#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/solver/fragments.h>
#include <ice_impact/utilities/input_error.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    namespace
    {
      std::string
      format(const double x)
      {
        std::ostringstream s;
        s << x;
        return s.str();
      }
    } // namespace


    ExplicitSolver::ExplicitSolver(const MPI_Comm                                   communicator,
                                   std::vector<Body>                                bodies_,
                                   std::vector<std::shared_ptr<Contact::Interface>> contact_interfaces,
                                   const ElementSettings &                          element_settings,
                                   const TimeSettings &                             time_settings)
      : communicator(communicator)
      , bodies(std::move(bodies_))
      , interfaces(std::move(contact_interfaces))
      , element_settings(element_settings)
      , time(time_settings)
      , triangulation(communicator)
      , dof_handler(triangulation)
      , erosion(time_settings)
    {
      fe.push_back(FESystem<3>(FE_Q<3>(1), 3));
      fe.push_back(FESystem<3>(FE_Nothing<3>(), 3));
      AssertThrow(!bodies.empty(), ExcMessage("a run needs at least one body"));
      for (unsigned int b = 0; b < bodies.size(); ++b)
        for (unsigned int c = 0; c < bodies[b].component_names.size(); ++c)
          parts.push_back({b, c,
                           bodies[b].component_names.size() == 1 ?
                             bodies[b].name :
                             bodies[b].name + "/" + bodies[b].component_names[c]});
      energy.reset(parts.size(), interfaces.size());
    }


    ExplicitSolver::~ExplicitSolver()
    {
      dof_handler.clear();
    }


    void
    ExplicitSolver::setup()
    {
      // Bodies that overlap deeper than contact can see would run with no
      // force between them; bodies placed touching are fine.
      if (const Overlap overlap = deepest_overlap(bodies); overlap.depth > 0)
        {
          const BoundingBox<3> box(bodies[overlap.outer].mesh->get_vertices());
          const double size = box.get_boundary_points().first.distance(box.get_boundary_points().second);
          if (overlap.depth > 1e-6 * size)
            throw InputError("Bodies/" + bodies[overlap.inner].name + "/Placement/Translation",
                             "a node of body '" + bodies[overlap.inner].name + "' at (" +
                               format(overlap.point[0]) + ", " + format(overlap.point[1]) + ", " +
                               format(overlap.point[2]) + ") lies inside body '" +
                               bodies[overlap.outer].name + "', " + format(overlap.depth) +
                               " m deep: the bodies overlap at t = 0; place them apart or "
                               "touching (contact acts once they meet)");
        }
      create_coarse_mesh();

      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && time.initially_eroded.selects(cell->center(), {}, length_scale))
          cell->set_active_fe_index(eroded_fe);
      distribute_and_build();
      build_elements(nullptr, {});
      report_crack_band_snap_back();
      build_nodal_data();
      const std::vector<ProbeMotion> probes = probe_motions();
      for (unsigned int p = 0; p < probes.size(); ++p)
        if (probes[p].nodes == 0)
          throw InputError("Output/Probes", "probe '" + probes[p].name + "' selects no node of body '" +
                                              bodies[probe_nodes[p].body].name + "'");
      set_temperatures();
      release_body_meshes();
      for (const auto &interface : interfaces)
        interface->setup(contact_view(), true);

      // Initial velocity (doc/formulation.md); v^{1/2} = v^0: the first
      // half step is taken without forces (f^0 = 0, gravity included).
      for (unsigned int k = 0; k < owned_nodes.size(); ++k)
        {
          const unsigned int        i  = owned_nodes[k];
          const BoundaryConditions &bc = bodies[owned_node_bodies[k]].boundary_conditions;
          const Point<3> x(nodal.reference_position.local_element(i), nodal.reference_position.local_element(i + 1),
                           nodal.reference_position.local_element(i + 2));
          if (bc.initial_velocity_region.selects(x, {}, length_scale))
            for (unsigned int c = 0; c < 3; ++c)
              nodal.velocity.local_element(i + c) = bc.initial_velocity_function ?
                                                bc.initial_velocity_function->value(x, c) :
                                                bc.initial_velocity[c];
        }
      double no_correction = 0;
      loads.apply_prescribed_velocities(nodal, 1., 0., no_correction);
      nodal.velocity.update_ghost_values();
      energy.start(local_kinetic_energy());

      const double stable = estimate_stable_time_step();
      if (time.fixed_time_step > 0)
        {
          if (time.fixed_time_step > stable)
            throw InputError("Time/Fixed time step",
                             "exceeds the stable time step of the mesh times the safety "
                             "factor (" +
                               format(stable) + " s)");
          dt = time.fixed_time_step;
        }
      else
        dt = stable;
    }


    void
    ExplicitSolver::create_coarse_mesh(const std::vector<unsigned int> &cells_per_rank)
    {
      // Vertices are not merged: bodies that touch stay separate and meet
      // only through contact.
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
      AssertThrow(cells_per_rank.empty() ||
                    std::accumulate(cells_per_rank.begin(), cells_per_rank.end(), 0u) ==
                      mesh.n_active_cells(),
                  ExcMessage("the partition to restore has " +
                             std::to_string(std::accumulate(cells_per_rank.begin(),
                                                            cells_per_rank.end(), 0u)) +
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


    double
    ExplicitSolver::part_weight(const unsigned int part) const
    {
      return bodies[parts[part].body].technology->partition_weight();
    }


    void
    ExplicitSolver::distribute_and_build()
    {
      dof_handler.distribute_dofs(fe);
      DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant);
      const IndexSet owned = dof_handler.locally_owned_dofs();
      interface_histories.resize(interfaces.size());
      std::vector<VectorType *> interface_vectors;
      for (auto &h : interface_histories)
        {
          interface_vectors.push_back(&h.force);
          interface_vectors.push_back(&h.state);
        }
      nodal.reinit(owned, locally_relevant, communicator, interface_vectors);

      std::vector<types::global_dof_index> dofs(fe[active_fe].n_dofs_per_cell());
      boundary_cell.assign(triangulation.n_active_cells(), 0);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial() && cell->active_fe_index() == active_fe)
          {
            cell->get_dof_indices(dofs);
            for (unsigned int k = 0; k < dofs.size(); ++k)
              {
                nodal.reference_position(dofs[k]) = cell->vertex(k / 3)[k % 3];
                if (cell->is_locally_owned() && !nodal.displacement.in_local_range(dofs[k]))
                  boundary_cell[cell->active_cell_index()] = 1;
              }
          }
      reset_element_flags();
    }


    void
    ExplicitSolver::reset_element_flags()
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
      erosion.set_departed_cells(0);
    }


    void
    ExplicitSolver::exchange_element_flags()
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


    Contact::SolverView
    ExplicitSolver::contact_view() const
    {
      Contact::SolverView view;
      view.communicator       = communicator;
      view.dof_handler        = &dof_handler;
      view.has_element        = &has_element;
      view.reference_position = &nodal.reference_position;
      view.displacement       = &nodal.displacement;
      view.velocity           = &nodal.velocity;
      view.mass               = &nodal.mass;
      view.nodes              = &owned_nodes;
      view.surface            = &surface;
      view.length_scale       = length_scale;
      // The rigid plate measures penetration in the frame of the first
      // deformable body with a driven layer (the iceberg's back layer).
      for (const Body &b : bodies)
        if (!b.is_rigid() && !b.boundary_conditions.driven.empty())
          {
            view.body_velocity = b.boundary_conditions.driven_velocity;
            break;
          }
      for (const Body &b : bodies)
        {
          view.body_names.push_back(b.name);
          view.body_is_rigid.push_back(b.is_rigid());
        }
      return view;
    }


    void
    ExplicitSolver::release_body_meshes()
    {
      for (Body &b : bodies)
        b.mesh.reset();
      // Building the meshes leaves freed pages in the allocator's arenas;
      // hand them back so that the resident memory is what the run holds.
      malloc_trim(0);
    }


    void
    ExplicitSolver::set_temperatures()
    {
      // Depth below each body's own exposed surface (doc/temperature_profiles.md).
      std::vector<std::unique_ptr<Geometry::SurfaceDistance>> distances;
      for (const Body &b : bodies)
        distances.push_back(std::make_unique<Geometry::SurfaceDistance>(*b.mesh, b.held_boundary_ids));
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          const unsigned int    b      = parts[element_cells[e]->material_id()].body;
          Material::PointState &state  = elements.states[e];
          const Point<3>        center = element_cells[e]->center();
          state.depth = distances[b]->n_exposed_faces() > 0 ? (*distances[b])(center) : 0.;
          state.temperature = bodies[b].temperature_profile ?
                                bodies[b].temperature_profile->temperature(state.depth) :
                                0.;
          bodies[b].material->initialize_point(state, elements.history_row(e));
          for (unsigned int k = 0; k < elements.n_points[e]; ++k)
            {
              const unsigned int point     = elements.first_point[e] + k;
              elements.points[point].depth       = state.depth;
              elements.points[point].temperature = state.temperature;
              bodies[b].material->initialize_point(elements.points[point],
                                                   elements.point_history_row(point));
            }
        }
    }


    std::vector<VectorType *>
    ExplicitSolver::nodal_fields()
    {
      std::vector<VectorType *> fields = nodal.carried_by_cells();
      for (auto &h : interface_histories)
        {
          fields.push_back(&h.force);
          fields.push_back(&h.state);
        }
      return fields;
    }


  } // namespace Solver
} // namespace IceImpact
