#include <deal.II/base/bounding_box.h>

#include <ice_impact/solver/body_overlap.h>
#include <ice_impact/solver/crack_band_check.h>
#include <ice_impact/solver/element_builder.h>
#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/solver/initial_temperatures.h>
#include <ice_impact/utilities/input_error.h>

#include <malloc.h>

#include <algorithm>

#include <sstream>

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
      , element_settings(element_settings)
      , time(time_settings)
      , mesh(communicator)
      , contacts(std::move(contact_interfaces))
      , erosion(time_settings)
    {
      AssertThrow(!bodies.empty(), ExcMessage("a run needs at least one body"));
      for (unsigned int b = 0; b < bodies.size(); ++b)
        for (unsigned int c = 0; c < bodies[b].component_names.size(); ++c)
          parts.push_back({b, c,
                           bodies[b].component_names.size() == 1 ?
                             bodies[b].name :
                             bodies[b].name + "/" + bodies[b].component_names[c]});
      energy.reset(parts.size(), contacts.size());
      // Contact acts every step on nodes of subcycled elements, as fast
      // elements do at a junction, but no junction layer is possible on a
      // surface that may touch anywhere: rate 4 across contact gained 1.4-6 %
      // energy on the two-bar impact, rate 2 kept it within 0.5 % (test
      // subcycled_two_bar; doc/formulation.md, "Multi-rate time stepping").
      const unsigned int across_contact = 2;
      subcycling.configure(time.subcycling,
                           contacts.size() > 0 ? std::min(time.subcycling_largest_ratio, across_contact) :
                                                 time.subcycling_largest_ratio,
                           parts.size());
    }


    ExplicitSolver::~ExplicitSolver() = default;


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
      mesh.create(bodies, [this](const unsigned int part) { return part_weight(part); });

      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && time.initially_eroded.selects(cell->center(), {}, mesh.length_scale))
          cell->set_active_fe_index(mesh.eroded_fe);
      distribute_and_build();
      build_elements(nullptr, {});
      warn_of_crack_band_snap_back(bodies, element_sets, elements, communicator);
      build_nodal_data();
      const std::vector<ProbeMotion> probes = probe_motions();
      for (unsigned int p = 0; p < probes.size(); ++p)
        if (probes[p].nodes == 0)
          throw InputError("Output/Probes", "probe '" + probes[p].name + "' selects no node of body '" +
                                              bodies[node_sets.probes[p].body].name + "'");
      set_initial_temperatures(bodies, parts, element_cells, elements);
      release_body_meshes();
      contacts.setup(contact_view(), true);

      // Initial velocity (doc/formulation.md); v^{1/2} = v^0: the first
      // half step is taken without forces (f^0 = 0, gravity included).
      for (unsigned int k = 0; k < node_sets.owned.size(); ++k)
        {
          const unsigned int        i  = node_sets.owned[k];
          const BoundaryConditions &bc = bodies[node_sets.owned_body[k]].boundary_conditions;
          const Point<3> x(nodal.reference_position.local_element(i), nodal.reference_position.local_element(i + 1),
                           nodal.reference_position.local_element(i + 2));
          if (bc.initial_velocity_region.selects(x, {}, mesh.length_scale))
            for (unsigned int c = 0; c < 3; ++c)
              nodal.velocity.local_element(i + c) = bc.initial_velocity_function ?
                                                bc.initial_velocity_function->value(x, c) :
                                                bc.initial_velocity[c];
        }
      double no_correction = 0;
      loads.apply_prescribed_velocities(nodal, 1., 0., no_correction);
      nodal.velocity.update_ghost_values();
      energy.start(local_kinetic_energy());

      std::vector<double> part_steps;
      const double        stable = estimate_stable_time_step(&part_steps);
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
      subcycling.plan_rates(part_steps, dt, true);
      if (subcycling.subcycles_any() && Utilities::MPI::n_mpi_processes(communicator) > 1)
        rebalance_for_rates();
    }


    void
    ExplicitSolver::rebalance_for_rates()
    {
      // The cells were cut by their work per step; a subcycled part's work
      // is a fraction of it (part_weight()), so cut again.
      std::vector<int> previous_index(mesh.triangulation.n_active_cells(), -1);
      for (unsigned int e = 0; e < elements.size(); ++e)
        previous_index[element_cells[e]->active_cell_index()] = e;
      ElementArrays previous = std::move(elements);
      element_cells.clear();
      compact_departed_cells(true, std::move(previous), std::move(previous_index));
      build_nodal_data();
      contacts.setup(contact_view(), false);
    }


    double
    ExplicitSolver::part_weight(const unsigned int part) const
    {
      return bodies[parts[part].body].technology->partition_weight() / subcycling.rate(part);
    }


    void
    ExplicitSolver::distribute_and_build()
    {
      mesh.distribute_dofs();
      erosion.set_departed_cells(0);
      std::vector<VectorType *> carried = contacts.nodal_vectors();
      for (VectorType *v : subcycling.nodal_vectors())
        carried.push_back(v);
      nodal.reinit(mesh.dof_handler.locally_owned_dofs(), mesh.locally_relevant, communicator, carried);
      subcycling.reinit(nodal.force);

      std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (!cell->is_artificial() && cell->active_fe_index() == mesh.active_fe)
          {
            cell->get_dof_indices(dofs);
            for (unsigned int k = 0; k < dofs.size(); ++k)
              nodal.reference_position(dofs[k]) = cell->vertex(k / 3)[k % 3];
          }
    }


    void
    ExplicitSolver::build_elements(const ElementArrays *previous, const std::vector<int> &previous_index)
    {
      const ElementBuilder builder(mesh, bodies, parts, *nodal.displacement.get_partitioner());
      std::vector<ElementBuilder::CellIterator> cells = builder.cells_in_sets(element_sets, subcycling.enabled());
      subcycling.set_adjacent_parts(element_sets.get_adjacent_parts());
      elements      = builder.build(cells, previous, previous_index);
      element_cells = std::move(cells);

      std::vector<NonlocalAverage::Range> averaged;
      for (const ElementSet &set : element_sets)
        if (set.technology->regularises_failure())
          averaged.push_back({set.begin, set.end, set.body, set.material->nonlocal_failure_length(),
                              set.material->nonlocal_failure_strain()});
      nonlocal_average.reinit(averaged, elements, nodal.displacement, communicator);
    }


    Contact::SolverView
    ExplicitSolver::contact_view() const
    {
      Contact::SolverView view;
      view.communicator       = communicator;
      view.dof_handler        = &mesh.dof_handler;
      view.has_element        = &mesh.has_element;
      view.reference_position = &nodal.reference_position;
      view.displacement       = &nodal.displacement;
      view.velocity           = &nodal.velocity;
      view.mass               = &nodal.mass;
      view.nodes              = &node_sets.owned;
      view.surface            = &surface;
      view.length_scale       = mesh.length_scale;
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


    std::vector<VectorType *>
    ExplicitSolver::nodal_fields()
    {
      std::vector<VectorType *> fields = nodal.carried_by_cells();
      for (VectorType *v : contacts.nodal_vectors())
        fields.push_back(v);
      for (VectorType *v : subcycling.nodal_vectors())
        fields.push_back(v);
      return fields;
    }


  } // namespace Solver
} // namespace IceImpact
