// Kinematic node-to-surface contact (doc/formulation.md, "Kinematic
// node-to-surface contact"): the velocities of the nodes and faces in
// contact corrected so that no node will be behind a face after the next
// step, by Jacobi sweeps over the constraints.

#include <deal.II/base/mpi.h>

#include <ice_impact/contact/node_to_surface.h>

#include "face_projection.h"

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Contact
  {
    using namespace dealii;


    int
    NodeToSurface::approached_face(const unsigned int s, Projection &point, double &now_gap) const
    {
      // Of the faces that slave s will be behind at t^{n+2} (projection on
      // the face, -d_max < g < 0), the one it approaches fastest, i.e. the
      // one it is crossing: g(t^{n+1}) - g(t^{n+2}) largest. At an edge of
      // the other body a node that enters its end face also lies in the
      // plane of the side face, which tilts by round-off; the shallowest
      // face would push it sideways.
      const double *x        = predicted.begin() + slaves[s];
      const double *x_now    = position.begin() + slaves[s];
      double        fastest  = -std::numeric_limits<double>::infinity();
      int           chosen   = -1;
      for (unsigned int c = offsets[s]; c < offsets[s + 1]; ++c)
        {
          const unsigned int k     = candidates[c];
          const FacePlane &  plane = predicted_planes[k];
          const double       depth = parameters.max_penetration_factor * plane.size;
          if (!plane.may_touch(x, depth, depth, 0.02 * plane.size))
            continue;
          double xa[4][3], xa_now[4][3];
          for (unsigned int a = 0; a < 4; ++a)
            for (unsigned int d = 0; d < 3; ++d)
              {
                xa[a][d]     = predicted.local_element(faces[k].nodes[a] + d);
                xa_now[a][d] = position.local_element(faces[k].nodes[a] + d);
              }
          const Projection p = project(x, xa);
          if (!p.inside || !(p.gap < -1e-9 * plane.size) || !(p.gap > -depth))
            continue;
          const Projection now      = project(x_now, xa_now);
          const double     approach = now.gap - p.gap;
          if (now.gap > -depth && approach > fastest)
            {
              fastest = approach;
              chosen  = k;
              point   = p;
              now_gap = now.gap;
            }
        }
      return chosen;
    }


    void
    NodeToSurface::collect_constraints()
    {
      // Every slave behind a face at t^{n+2} (approached_face()) asks for
      // the impulse that closes its gap, shared by it and the face's nodes
      // through their masses; C_i (constraints) counts Σ |β_i| per node.
      const unsigned int n_local = partitioner->locally_owned_size() + partitioner->n_ghost_indices();
      for (unsigned int i = 0; i < n_local; ++i)
        predicted.local_element(i) = position.local_element(i) + predicted_step * velocity.local_element(i);
      update_planes(candidate_faces, predicted, predicted_planes);
      active.clear();
      constraints = 0.;
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          Projection p;
          double     now_gap;
          const int  chosen = approached_face(s, p, now_gap);
          if (chosen < 0)
            continue;
          const unsigned int i    = slaves[s];
          const Face &       face = faces[chosen];
          // A node that is already behind the face now (a face exposed by
          // erosion across it) is held where it is, not shot out.
          const double size   = predicted_planes[chosen].size;
          const double target = now_gap < -1e-9 * size ? now_gap : 0.;
          if (p.gap >= target - 1e-6 * size)
            continue;
          // A rigid body's nodes move as prescribed: infinite mass.
          Constraint c;
          c.slave       = s;
          c.face        = chosen;
          c.closing     = target - p.gap;
          c.node_weight = view.body_is_rigid[slave_bodies[s]] ? 0. : 1 / mass.local_element(i);
          c.face_weight = view.body_is_rigid[face.source.body] ? 0. : 1.;
          if (c.node_weight == 0 && c.face_weight == 0)
            continue;
          double v_rel[3], vn = 0;
          for (unsigned int d = 0; d < 3; ++d)
            v_rel[d] = velocity.local_element(i + d);
          for (unsigned int a = 0; a < 4; ++a)
            {
              c.N[a] = std::abs(p.N[a]) > 1e-12 ? p.N[a] : 0.;
              for (unsigned int d = 0; d < 3; ++d)
                v_rel[d] -= c.N[a] * velocity.local_element(face.nodes[a] + d);
            }
          for (unsigned int d = 0; d < 3; ++d)
            {
              c.normal[d] = p.normal[d];
              vn += v_rel[d] * p.normal[d];
            }
          for (unsigned int d = 0; d < 3; ++d)
            c.slip[d] = v_rel[d] - vn * p.normal[d];
          constraints.local_element(i) += c.node_weight > 0 ? 1. : 0.;
          for (unsigned int a = 0; a < 4; ++a)
            constraints.local_element(face.nodes[a]) += c.face_weight * std::abs(c.N[a]);
          touched[s] = true;
          active.push_back(c);
        }
    }


    void
    NodeToSurface::apply_constraints()
    {
      // Each impulse divided by its row sum Σ_i |β_i| C_i / m_i (see
      // correct_velocities()); the velocity changes summed over the ranks.
      constraints.compress(VectorOperation::add);
      constraints.update_ghost_values();
      correction     = 0.;
      const double mu = contact.friction_coefficient;
      for (const Constraint &c : active)
        {
          const unsigned int i    = slaves[c.slave];
          const Face &       face = faces[c.face];
          double             row  = c.node_weight * constraints.local_element(i);
          for (unsigned int a = 0; a < 4; ++a)
            row += c.face_weight * std::abs(c.N[a]) * constraints.local_element(face.nodes[a]) /
                   mass.local_element(face.nodes[a]);
          // The normal impulse: Δg = Δt (Δv_node - Σ N_a Δv_a)·n.
          const double J = c.closing / (predicted_step * row);
          // Coulomb friction on the impulse: at most μ J, at most what
          // stops the relative sliding.
          double slip = 0;
          for (unsigned int d = 0; d < 3; ++d)
            slip += c.slip[d] * c.slip[d];
          slip                  = std::sqrt(slip);
          const double friction = slip > 0 ? std::min(mu * J, slip / row) / slip : 0.;
          for (unsigned int d = 0; d < 3; ++d)
            {
              const double impulse = J * c.normal[d] - friction * c.slip[d];
              correction.local_element(i + d) += impulse * c.node_weight;
              for (unsigned int a = 0; a < 4; ++a)
                correction.local_element(face.nodes[a] + d) -=
                  c.face_weight * c.N[a] * impulse / mass.local_element(face.nodes[a]);
            }
        }
      constraints.zero_out_ghost_values();
      correction.compress(VectorOperation::add);
      for (const unsigned int i : view.surface->owned_nodes)
        for (unsigned int d = 0; d < 3; ++d)
          velocity.local_element(i + d) += correction.local_element(i + d);
      velocity.update_ghost_values();
    }


    ContactTotals
    NodeToSurface::correct_velocities(const Step &      step,
                                      const double      next_step,
                                      const double      step_mean,
                                      const VectorType &force,
                                      VectorType &      solver_velocity,
                                      NodalHistory &    history,
                                      double &          kinetic_correction)
    {
      ContactTotals totals;
      if (!parameters.kinematic)
        return totals;
      // The free velocities v^{n+3/2} of the surface nodes, here and on the
      // ranks that hold their faces.
      for (const unsigned int i : view.surface->owned_nodes)
        for (unsigned int d = 0; d < 3; ++d)
          velocity.local_element(i + d) = solver_velocity.local_element(i + d);
      velocity.update_ghost_values();
      predicted_step = next_step;

      // Jacobi sweeps (doc/formulation.md, "Kinematic node-to-surface
      // contact"). Constraints that share nodes (a pair seen from both
      // sides, two passes; neighbouring nodes on one face) would each close
      // the same gap, so an impulse is divided, instead of by its own
      // weight w = Σ_i β_i² / m_i (β = 1 for the node, -N_a for the face's
      // nodes), by the row sum Σ_i |β_i| C_i / m_i with C_i = Σ |β_i| over
      // the constraints at node i: the iteration never overshoots, momentum
      // stays exact, and a pair seen from both sides closes in one sweep.
      // Repeated until no node is behind by more than 10⁻⁶ of its face size.
      touched.assign(slaves.size(), false);
      constexpr unsigned int max_sweeps = 50;
      for (unsigned int sweep = 0; sweep < max_sweeps; ++sweep)
        {
          collect_constraints();
          if (Utilities::MPI::sum(static_cast<unsigned int>(active.size()), view.communicator) == 0)
            break;
          apply_constraints();
        }

      // The velocity changes as forces m Δv / Δt_mean of step n+1, booked
      // with the trapezoidal work of every contact force.
      kinetic_correction = 0;
      for (const unsigned int i : view.surface->owned_nodes)
        for (unsigned int d = 0; d < 3; ++d)
          {
            const double m     = view.mass->local_element(i + d);
            const double dv    = velocity.local_element(i + d) - solver_velocity.local_element(i + d);
            const double v_old = solver_velocity.local_element(i + d) - step_mean * force.local_element(i + d) / m;
            const double f_new = m * dv / step_mean;
            const double f_old = history.force.local_element(i + d);
            if (f_new == 0 && f_old == 0)
              continue;
            kinetic_correction += 0.5 * m * v_old * dv;
            totals.contact_work -= 0.5 * (f_old + f_new) * step.time_step * v_old;
            solver_velocity.local_element(i + d) += dv;
            history.force.local_element(i + d) = f_new;
          }
      totals.n_contact_nodes = std::count(touched.begin(), touched.end(), true);
      return totals;
    }
  } // namespace Contact
} // namespace IceImpact
