#include <ice_impact/solver/nodal_loads.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    void
    NodalLoads::clear_prescribed()
    {
      prescribed_entries.clear();
      prescribed_is_driven.clear();
    }


    void
    NodalLoads::add_prescribed(const Body &b, const unsigned int node, const Point<3> &x,
                               const std::set<types::boundary_id> &boundary_ids, const double length_scale)
    {
      const BoundaryConditions &bc    = b.boundary_conditions;
      const bool                fixed = bc.fixed.selects(x, boundary_ids, length_scale);
      // A rigid body moves as a whole with its driven velocity.
      const bool driven = b.is_rigid() || bc.driven.selects(x, boundary_ids, length_scale);
      if (fixed && driven && !b.is_rigid())
        {
          std::ostringstream at;
          at << x[0] << ", " << x[1] << ", " << x[2];
          throw InputError("Bodies/" + b.name + "/Boundary conditions/Driven nodes",
                           "selects nodes that 'Fixed nodes' also selects (e.g. at " + at.str() + ")");
        }
      for (unsigned int c = 0; c < 3; ++c)
        {
          const bool        driven_c = driven && (b.is_rigid() || bc.driven_components[c]);
          const std::size_t before   = prescribed_entries.size();
          if (fixed)
            prescribed_entries.emplace_back(node + c, 0.);
          else if (driven_c)
            prescribed_entries.emplace_back(node + c, bc.driven_velocity[c]);
          else
            for (const auto &[axis, value] : bc.symmetry_planes)
              if (axis == c && std::abs(x[axis] - value) <= 1e-6 * length_scale)
                {
                  prescribed_entries.emplace_back(node + c, 0.);
                  break;
                }
          if (prescribed_entries.size() > before)
            prescribed_is_driven.push_back(driven_c && !fixed);
        }
    }


    void
    NodalLoads::set_mass_damping(const std::vector<Body> &bodies, const std::vector<unsigned int> &nodes,
                                 const std::vector<unsigned int> &node_bodies, const unsigned int n_owned_entries)
    {
      damping_rate.clear();
      if (std::none_of(bodies.begin(), bodies.end(),
                       [](const Body &b) { return b.boundary_conditions.mass_damping > 0; }))
        return;
      damping_rate.assign(n_owned_entries, 0.);
      for (unsigned int k = 0; k < nodes.size(); ++k)
        for (unsigned int c = 0; c < 3; ++c)
          damping_rate[nodes[k] + c] = bodies[node_bodies[k]].boundary_conditions.mass_damping;
    }


    void
    NodalLoads::find_pressure_faces(const DistributedMesh &mesh, const std::vector<Body> &bodies,
                                    const std::vector<Part> &parts, const Utilities::MPI::Partitioner &partitioner)
    {
      // The faces' last forces are carried over by cell and face.
      std::map<std::pair<CellId, unsigned int>, Tensor<1, 3>> previous_forces;
      for (unsigned int f = 0; f < pressure_faces.size(); ++f)
        previous_forces[pressure_face_keys[f]] = pressure_faces[f].force;
      pressure_faces.clear();
      pressure_face_keys.clear();
      std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
      // deal.II numbers a face's vertices lexicographically; 0, 1, 3, 2 is cyclic.
      constexpr unsigned int cyclic[4] = {0, 1, 3, 2};
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned() || !mesh.has_element[cell->active_cell_index()])
            continue;
          const unsigned int b  = parts[cell->material_id()].body;
          const auto &       bc = bodies[b].boundary_conditions;
          if (!bc.pressure)
            continue;
          cell->get_dof_indices(dofs);
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() && bc.pressure_boundaries.count(cell->face(f)->boundary_id()))
              {
                PressureFace face;
                face.body   = b;
                face.center = cell->face(f)->center();
                for (unsigned int a = 0; a < 4; ++a)
                  face.nodes[a] = partitioner.global_to_local(
                    dofs[3 * GeometryInfo<3>::face_to_cell_vertices(f, cyclic[a])]);
                // Outward: the area vector (diagonals' cross product) points
                // away from the cell's centre.
                const Point<3> x0 = cell->face(f)->vertex(cyclic[0]), x1 = cell->face(f)->vertex(cyclic[1]),
                               x2 = cell->face(f)->vertex(cyclic[2]), x3 = cell->face(f)->vertex(cyclic[3]);
                if (cross_product_3d(x2 - x0, x3 - x1) * (face.center - cell->center()) < 0)
                  std::swap(face.nodes[1], face.nodes[3]);
                const auto key = std::make_pair(cell->id(), f);
                const auto old = previous_forces.find(key);
                face.force     = old != previous_forces.end() ? old->second : Tensor<1, 3>();
                pressure_faces.push_back(face);
                pressure_face_keys.push_back(key);
              }
        }
    }


    Tensor<1, 3>
    NodalLoads::pressure_face_force(const std::vector<Body> &bodies, const NodalState &nodal,
                                    const PressureFace &face, const double time)
    {
      Function<3> &function = *bodies[face.body].boundary_conditions.pressure;
      function.set_time(time);
      const double p = function.value(face.center);
      Point<3>     x[4];
      for (unsigned int a = 0; a < 4; ++a)
        for (unsigned int c = 0; c < 3; ++c)
          x[a][c] = nodal.reference_position.local_element(face.nodes[a] + c) +
                    nodal.displacement.local_element(face.nodes[a] + c);
      return -0.125 * p * cross_product_3d(x[2] - x[0], x[3] - x[1]);
    }


    double
    NodalLoads::add_pressure_forces(const std::vector<Body> &bodies, NodalState &nodal, const double time,
                                    const double time_step)
    {
      // A follower load: p(X_c, t) on the current area vector of the face,
      // ½ (x_3 − x_1) × (x_4 − x_2), the exact ∫ n dA of a bilinear face,
      // a quarter to each node (exact for a parallelogram under uniform p).
      double work = 0;
      for (PressureFace &face : pressure_faces)
        {
          const Tensor<1, 3> F = pressure_face_force(bodies, nodal, face, time);
          for (unsigned int a = 0; a < 4; ++a)
            for (unsigned int c = 0; c < 3; ++c)
              {
                nodal.force.local_element(face.nodes[a] + c) += F[c];
                work += 0.5 * (face.force[c] + F[c]) * time_step * nodal.velocity.local_element(face.nodes[a] + c);
              }
          face.force = F;
        }
      return work;
    }


    void
    NodalLoads::set_pressure_forces(const std::vector<Body> &bodies, const NodalState &nodal, const double time)
    {
      for (PressureFace &face : pressure_faces)
        face.force = pressure_face_force(bodies, nodal, face, time);
    }


    void
    NodalLoads::add_mass_damping(NodalState &nodal, const double time_step, EnergyAccount &energy)
    {
      // f = -α m v^{n+½} at step n+1, booked as dissipation.
      for (unsigned int i = 0; i < damping_rate.size(); ++i)
        if (damping_rate[i] > 0)
          {
            const double v = nodal.velocity.local_element(i);
            const double f = -damping_rate[i] * nodal.mass.local_element(i) * v;
            energy.book_damping(-(0.5 * (nodal.damping_force.local_element(i) + f) * time_step * v));
            nodal.damping_force.local_element(i) = f;
            nodal.force.local_element(i) += f;
          }
    }


    double
    NodalLoads::add_gravity(const std::vector<Body> &bodies, const std::vector<unsigned int> &nodes,
                            const std::vector<unsigned int> &node_bodies, NodalState &nodal, const double time_step,
                            const bool first_step)
    {
      // Its work, ½ (f^n + f^{n+1})·Δt v^{n+½} with f constant, is Δt f·v
      // but in the first step, which starts from f^0 = 0 (v^{½} = v^0).
      if (std::all_of(bodies.begin(), bodies.end(),
                      [](const Body &b) { return b.boundary_conditions.gravity.norm_square() == 0; }))
        return 0; // no pass over the nodes where nothing is loaded
      double power = 0;
      for (unsigned int k = 0; k < nodes.size(); ++k)
        {
          const Tensor<1, 3> &g = bodies[node_bodies[k]].boundary_conditions.gravity;
          for (unsigned int c = 0; c < 3; ++c)
            {
              const unsigned int i = nodes[k] + c;
              const double       f = nodal.mass.local_element(i) * g[c];
              nodal.force.local_element(i) += f;
              power += f * nodal.velocity.local_element(i);
            }
        }
      return (first_step ? 0.5 : 1.) * time_step * power;
    }


    double
    NodalLoads::apply_prescribed_velocities(NodalState &nodal, const double dt_mean, const double previous_step,
                                            double &kinetic) const
    {
      // Called after the free update v = v^{n+½} + Δt_mean f/m. The reaction
      // R^{n+1} = m (v_prescribed - v^{n+½}) / Δt_mean - f^{n+1}
      //         = m (v_prescribed - v_free) / Δt_mean
      // does the work ½ (R^n + R^{n+1}) · Δu^{n+½} over the step, and the
      // kinetic energy product is corrected for the override.
      double work = 0;
      for (const auto &[i, value] : prescribed_entries)
        {
          const double m      = nodal.mass.local_element(i);
          const double v_free = nodal.velocity.local_element(i);
          if (previous_step > 0)
            {
              const double v_old = v_free - dt_mean * nodal.force.local_element(i) / m;
              const double R     = m * (value - v_free) / dt_mean;
              work += 0.5 * (nodal.reaction.local_element(i) + R) * v_old * previous_step;
              kinetic += 0.5 * m * v_old * (value - v_free);
              nodal.reaction.local_element(i) = R;
            }
          nodal.velocity.local_element(i) = value;
        }
      return work;
    }


    Tensor<1, 3>
    NodalLoads::local_driven_reaction(const NodalState &nodal) const
    {
      Tensor<1, 3> local;
      for (unsigned int k = 0; k < prescribed_entries.size(); ++k)
        if (prescribed_is_driven[k])
          local[prescribed_entries[k].first % 3] += nodal.reaction.local_element(prescribed_entries[k].first);
      return local;
    }
  } // namespace Solver
} // namespace IceImpact
