#include <deal.II/base/mpi.h>

#include <ice_impact/contact/node_to_surface.h>
#include <ice_impact/utilities/input_error.h>

#include "bucket_grid.h"
#include "face_projection.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

namespace IceImpact
{
  namespace Contact
  {
    using namespace dealii;

    using namespace BucketSearch;


    namespace
    {
      /** √(area) of a face with vertices @p xa in cyclic order. */
      double
      face_size(const double (&xa)[4][3])
      {
        double d1[3], d2[3];
        for (unsigned int d = 0; d < 3; ++d)
          {
            d1[d] = xa[2][d] - xa[0][d];
            d2[d] = xa[3][d] - xa[1][d];
          }
        const double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                             d1[0] * d2[1] - d1[1] * d2[0]};
        return std::sqrt(0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
      }


      /**
       * The slaves and faces that can form a candidate pair at all. A
       * candidate pair is a slave inside a face's grown box whose bodies the
       * rule pairs; so a slave of body b must lie in the union of the grown
       * boxes of the faces of a body that b pairs with, and a face must
       * reach the box of the slaves of a body it pairs with (boxes per body
       * over all ranks). Leaving the others out of the bucket grid changes
       * no candidate list, and keeps the search to where the bodies meet:
       * on the FPSO segment the hull away from the ice, 90 % of the surface,
       * and all of it for the ice's own self-contact.
       */
      void
      reachable_pairs(const std::vector<Box> &face_boxes, const std::vector<unsigned int> &face_bodies,
                      const std::vector<const double *> &slave_positions,
                      const std::vector<unsigned int> &slave_bodies, const unsigned int n_bodies,
                      const std::function<bool(unsigned int, unsigned int)> &pairing,
                      const MPI_Comm communicator, std::vector<unsigned int> &faces,
                      std::vector<bool> &slaves)
      {
        // Per body: the box of its slaves, then the union of its faces'
        // boxes; lows negated so that one maximum over the ranks takes both.
        std::vector<double> bounds(12 * n_bodies, -std::numeric_limits<double>::infinity());
        const auto          include = [&](const unsigned int part, const unsigned int body,
                                 const double *low, const double *high) {
          double *b = &bounds[(2 * body + part) * 6];
          for (unsigned int d = 0; d < 3; ++d)
            {
              b[d]     = std::max(b[d], -low[d]);
              b[d + 3] = std::max(b[d + 3], high[d]);
            }
        };
        for (unsigned int s = 0; s < slave_positions.size(); ++s)
          include(0, slave_bodies[s], slave_positions[s], slave_positions[s]);
        for (unsigned int k = 0; k < face_boxes.size(); ++k)
          include(1, face_bodies[k], &face_boxes[k][0], &face_boxes[k][3]);
        Utilities::MPI::max(bounds, communicator, bounds);
        const auto box_of = [&](const unsigned int part, const unsigned int body) {
          const double *b = &bounds[(2 * body + part) * 6];
          return Box{{-b[0], -b[1], -b[2], b[3], b[4], b[5]}};
        };

        faces.clear();
        for (unsigned int k = 0; k < face_boxes.size(); ++k)
          for (unsigned int b = 0; b < n_bodies; ++b)
            if (pairing(b, face_bodies[k]) && overlap(face_boxes[k], box_of(0, b), 0))
              {
                faces.push_back(k);
                break;
              }
        slaves.assign(slave_positions.size(), false);
        for (unsigned int s = 0; s < slave_positions.size(); ++s)
          for (unsigned int c = 0; c < n_bodies && !slaves[s]; ++c)
            if (pairing(slave_bodies[s], c))
              {
                const Box     box = box_of(1, c);
                const double *x   = slave_positions[s];
                slaves[s]         = x[0] >= box[0] && x[1] >= box[1] && x[2] >= box[2] &&
                            x[0] <= box[3] && x[1] <= box[4] && x[2] <= box[5];
              }
      }


      /**
       * The bucket grid over the boxes @p which of @p boxes, listed in
       * increasing order of @p which: each slave's candidates keep the order
       * of the faces.
       */
      BucketGrid
      grid_over(const std::vector<Box> &boxes, const std::vector<unsigned int> &which)
      {
        std::vector<Box> selected(which.size());
        Box              all = empty_box();
        for (unsigned int q = 0; q < which.size(); ++q)
          {
            selected[q] = boxes[which[q]];
            extend(all, &selected[q][0]);
            extend(all, &selected[q][3]);
          }
        return BucketGrid(selected, all);
      }
    } // namespace


    void
    NodeToSurface::FacePlane::distances(const double *x, double &normal_distance, double &lateral_squared) const
    {
      double r2       = 0;
      normal_distance = 0;
      for (unsigned int d = 0; d < 3; ++d)
        {
          const double r = x[d] - center[d];
          normal_distance += r * normal[d];
          r2 += r * r;
        }
      lateral_squared = r2 - normal_distance * normal_distance;
    }


    bool
    NodeToSurface::FacePlane::may_touch(const double *x, const double front, const double behind,
                                        const double lateral) const
    {
      double normal_distance, lateral_squared;
      distances(x, normal_distance, lateral_squared);
      const double l = radius + lateral;
      return normal_distance <= warp + front && normal_distance >= -warp - behind &&
             lateral_squared <= l * l;
    }


    NodeToSurface::FacePlane
    NodeToSurface::plane_of(const double (&xa)[4][3])
    {
      FacePlane p;
      double    d1[3], d2[3];
      for (unsigned int d = 0; d < 3; ++d)
        {
          p.center[d] = 0.25 * (xa[0][d] + xa[1][d] + xa[2][d] + xa[3][d]);
          d1[d]       = xa[2][d] - xa[0][d];
          d2[d]       = xa[3][d] - xa[1][d];
        }
      const double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                           d1[0] * d2[1] - d1[1] * d2[0]};
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      p.radius = p.warp = 0;
      p.size            = std::sqrt(0.5 * length);
      for (unsigned int d = 0; d < 3; ++d)
        p.normal[d] = length > 0 ? n[d] / length : 0.;
      for (unsigned int a = 0; a < 4; ++a)
        {
          double normal_distance, lateral_squared;
          p.distances(xa[a], normal_distance, lateral_squared);
          p.radius = std::max(p.radius, std::sqrt(lateral_squared + normal_distance * normal_distance));
          p.warp   = std::max(p.warp, std::abs(normal_distance));
        }
      return p;
    }


    // Of the faces the node has entered (projection on the face,
    // -d_max < g < 0), the shallowest decides -- unless the node lies in
    // front of a face that is nearer still: then it is outside the other
    // body, e.g. just below its bottom edge but within the projection
    // tolerance of its side face. Gaps within a band about zero count
    // neither way: at an edge of the other body the node may also lie in
    // the plane of a side face (bodies of one cross-section meeting end
    // to end), and must be pushed out through the face it entered. A
    // deforming side face tilts, so the node is found in front of it or
    // behind it by more than round-off (6e-11 m at 50 mm faces in test
    // two_bar_unequal); counted, the side face would be chosen or the
    // node judged outside, and its contact would drop for a step and come
    // back as a new, deep one that the penetration offset only holds. So
    // the band is 1e-6 of the face size, not round-off (doc/formulation.md,
    // "Node-to-surface penalty contact").
    // A node that was in contact at the last step (@p last_gap) looks for
    // the face whose gap continues its own (nearest to the last gap, in
    // front or behind): if that face is now in front, the node has left
    // through it; if the shallowest face would be a jump of the gap that
    // no motion of the step explains and the continued one is not, it
    // keeps to the continued one. It counts as outside only if it lies in
    // front of another face by more than the projection tolerance (0.005
    // of the face size, |ξ| ≤ 1.01), since its tributary area still bears
    // on the face it entered (doc/formulation.md, "Contact that
    // continues"). At an edge where
    // the bodies' sections meet, one end face bulging past the other's by
    // less (bulk viscosity's lateral pressure: 0.3 µm at 50 mm in test
    // subcycled_two_bar) would otherwise take the node out of contact, and
    // the other body's edge node would be pushed sideways through the
    // shallow side face instead of back through the end face.
    int
    NodeToSurface::entered_face(const unsigned int             s,
                                const VectorType &             positions,
                                const std::vector<FacePlane> & face_planes,
                                Projection &                   point,
                                bool *                         on_a_face,
                                const double *                 last_gap) const
    {
      const double *x      = positions.begin() + slaves[s];
      double        best   = -std::numeric_limits<double>::infinity();
      double        front  = std::numeric_limits<double>::infinity();
      double        beyond = std::numeric_limits<double>::infinity(); ///< in front by more than the tolerance
      int           chosen = -1, continued = -1;
      double        continuation = std::numeric_limits<double>::infinity(); ///< |g - last gap|
      bool          continued_in_front = false;
      Projection    continued_point;
      for (unsigned int c = offsets[s]; c < offsets[s + 1]; ++c)
        {
          const FacePlane &plane = face_planes[candidates[c]];
          const double     size  = plane.size;
          const double     depth = parameters.max_penetration_factor * size;
          if (!plane.may_touch(x, depth, depth, 0.02 * size))
            continue;
          double xa[4][3];
          for (unsigned int a = 0; a < 4; ++a)
            for (unsigned int d = 0; d < 3; ++d)
              xa[a][d] = positions.local_element(faces[candidates[c]].nodes[a] + d);
          const Projection p = project(x, xa);
          if (!p.inside)
            continue;
          const double band = 1e-6 * size;
          if (on_a_face && std::abs(p.gap) <= band)
            *on_a_face = true;
          const bool in_front = p.gap > band, entered = p.gap < -band && p.gap > -depth;
          if (in_front)
            {
              front = std::min(front, p.gap);
              if (p.gap > 0.005 * size)
                beyond = std::min(beyond, p.gap);
            }
          if (entered && p.gap > best)
            {
              best   = p.gap;
              chosen = candidates[c];
              point  = p;
            }
          if (last_gap && (in_front || entered) && std::abs(p.gap - *last_gap) < continuation)
            {
              continuation       = std::abs(p.gap - *last_gap);
              continued          = candidates[c];
              continued_in_front = in_front;
              continued_point    = p;
            }
        }
      if (continued >= 0)
        {
          if (continued_in_front)
            return -1;
          // The shallowest face would be a jump of the gap that no motion of
          // this step explains, the continued one is not: keep to it.
          const double jump = largest_approach + 1e-9 * face_planes[continued].size;
          if (continuation <= jump && (chosen < 0 || std::abs(best - *last_gap) > jump))
            {
              if (beyond <= -continued_point.gap)
                return -1;
              point = continued_point;
              return continued;
            }
          return chosen >= 0 && beyond > -best ? chosen : -1;
        }
      return chosen >= 0 && front > -best ? chosen : -1;
    }


    void
    NodeToSurface::update_planes(const std::vector<unsigned int> &which, const VectorType &x,
                                 std::vector<FacePlane> &p) const
    {
      p.resize(faces.size());
      for (const unsigned int k : which)
        {
          double xa[4][3];
          for (unsigned int a = 0; a < 4; ++a)
            for (unsigned int d = 0; d < 3; ++d)
              xa[a][d] = x.local_element(faces[k].nodes[a] + d);
          p[k] = plane_of(xa);
        }
    }


    NodeToSurface::NodeToSurface(const NodeToSurfaceSettings &settings)
      : parameters(settings)
    {}


    void
    NodeToSurface::setup(const SolverView &new_view, const ContactSettings &settings, const bool initial)
    {
      view    = new_view;
      contact = settings;
      slaves.clear();
      slave_bodies.clear();
      slave_dofs.clear();
      const auto &solver_partitioner = *view.displacement->get_partitioner();
      for (unsigned int k = 0; k < view.surface->owned_nodes.size(); ++k)
        {
          slaves.push_back(view.surface->owned_nodes[k]);
          slave_bodies.push_back(view.surface->owned_node_bodies[k]);
          slave_dofs.push_back(solver_partitioner.local_to_global(view.surface->owned_nodes[k]));
        }
      owned_faces = view.surface->owned_faces;
      partitioner.reset();

      // The margin follows the smallest face (current configuration).
      double smallest = std::numeric_limits<double>::infinity();
      for (const auto &face : owned_faces)
        {
          double xa[4][3];
          for (unsigned int a = 0; a < 4; ++a)
            {
              const unsigned int i = solver_partitioner.global_to_local(face.nodes[a]);
              for (unsigned int d = 0; d < 3; ++d)
                xa[a][d] = view.reference_position->local_element(i + d) +
                           view.displacement->local_element(i + d);
            }
          smallest = std::min(smallest, face_size(xa));
        }
      smallest = Utilities::MPI::min(smallest, view.communicator);
      margin   = std::isfinite(smallest) ? parameters.margin_factor * smallest : 0.;
      search();

      if (!initial)
        return;
      // Deepest penetration at the start: the bodies must not overlap. A
      // node that lies on a face of the other body touches it, whatever
      // other face it is behind (a plate node under the block's bottom face
      // is also behind its side faces): bodies placed in contact are fine.
      deepest_initial = 0;
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          Projection point;
          bool       touching = false;
          if (entered_face(s, point, &touching) >= 0 && !touching)
            deepest_initial = std::min(deepest_initial, point.gap);
        }
      deepest_initial = Utilities::MPI::min(deepest_initial, view.communicator);
    }


    void
    NodeToSurface::exchange_faces()
    {
      const std::vector<SurfaceFace> all = faces_within_reach();
      reinit_vectors(all);
      faces.resize(all.size());
      for (unsigned int k = 0; k < all.size(); ++k)
        {
          faces[k].source = all[k];
          for (unsigned int a = 0; a < 4; ++a)
            faces[k].nodes[a] = partitioner->global_to_local(all[k].nodes[a]);
        }
    }


    std::vector<SurfaceFace>
    NodeToSurface::faces_within_reach() const
    {
      const auto &solver_partitioner = *view.displacement->get_partitioner();
      const auto  current            = [&](const types::global_dof_index dof, double *x) {
        const unsigned int i = solver_partitioner.global_to_local(dof);
        for (unsigned int d = 0; d < 3; ++d)
          x[d] = view.reference_position->local_element(i + d) + view.displacement->local_element(i + d);
      };

      // Where this rank's slave nodes are, body by body; a face goes to
      // another rank if it is within reach of that rank's slaves of a body
      // it pairs with. (With one box per rank, a rank whose hull nodes
      // surround the ice got every face of the ice, also for the ice's
      // self-contact.)
      const unsigned int  n_bodies = view.body_names.size();
      std::vector<double> mine(6 * n_bodies);
      for (unsigned int b = 0; b < n_bodies; ++b)
        std::copy_n(empty_box().begin(), 6, mine.begin() + 6 * b);
      for (unsigned int s = 0; s < slave_dofs.size(); ++s)
        {
          double x[3];
          current(slave_dofs[s], x);
          Box box;
          std::copy_n(mine.begin() + 6 * slave_bodies[s], 6, box.begin());
          extend(box, x);
          std::copy_n(box.begin(), 6, mine.begin() + 6 * slave_bodies[s]);
        }
      const unsigned int  n_ranks = Utilities::MPI::n_mpi_processes(view.communicator);
      std::vector<double> gathered(6 * n_bodies * n_ranks);
      const int ierr = MPI_Allgather(mine.data(), 6 * n_bodies, MPI_DOUBLE, gathered.data(),
                                     6 * n_bodies, MPI_DOUBLE, view.communicator);
      AssertThrowMPI(ierr);
      const auto slave_box = [&](const unsigned int rank, const unsigned int body) {
        Box box;
        std::copy_n(gathered.begin() + 6 * (rank * n_bodies + body), 6, box.begin());
        return box;
      };
      const unsigned int me = Utilities::MPI::this_mpi_process(view.communicator);
      double                 largest_face = 0;
      std::vector<Box>       face_boxes(owned_faces.size(), empty_box());
      for (unsigned int k = 0; k < owned_faces.size(); ++k)
        {
          double xa[4][3];
          for (unsigned int a = 0; a < 4; ++a)
            {
              current(owned_faces[k].nodes[a], xa[a]);
              extend(face_boxes[k], xa[a]);
            }
          largest_face = std::max(largest_face, face_size(xa));
        }
      largest_face = Utilities::MPI::max(largest_face, view.communicator);
      const double reach = margin + parameters.max_penetration_factor * largest_face;

      std::map<unsigned int, std::vector<SurfaceFace>> outgoing;
      for (unsigned int r = 0; r < n_ranks; ++r)
        if (r != me)
          for (unsigned int k = 0; k < owned_faces.size(); ++k)
            for (unsigned int b = 0; b < n_bodies; ++b)
              {
                const Box box = slave_box(r, b);
                if (box[0] <= box[3] && pairing(b, owned_faces[k].body) &&
                    overlap(face_boxes[k], box, reach))
                  {
                    outgoing[r].push_back(owned_faces[k]);
                    break;
                  }
              }
      const auto incoming = Utilities::MPI::some_to_some(view.communicator, outgoing);

      std::vector<SurfaceFace> all = owned_faces;
      for (const auto &[rank, received] : incoming)
        all.insert(all.end(), received.begin(), received.end());
      return all;
    }


    void
    NodeToSurface::reinit_vectors(const std::vector<SurfaceFace> &known)
    {
      const IndexSet &owned = view.displacement->get_partitioner()->locally_owned_range();
      IndexSet        ghosts(owned.size());
      // Sorted and unique by a mark per node rather than a sort: every rank
      // may know most of the faces (a hull that spans the ice's whole box),
      // and sorting their ~10⁶ DoFs at each search took a tenth of the
      // FPSO run's time once erosion made the searches frequent.
      std::vector<bool> ghost_node(owned.size(), false);
      for (const auto &face : known)
        for (const auto node : face.nodes)
          if (!owned.is_element(node))
            ghost_node[node] = true;
      std::vector<types::global_dof_index> ghost_dofs;
      for (types::global_dof_index node = 0; node < ghost_node.size(); ++node)
        if (ghost_node[node])
          for (unsigned int d = 0; d < 3; ++d)
            ghost_dofs.push_back(node + d);
      ghosts.add_indices(ghost_dofs.begin(), ghost_dofs.end());
      ghosts.compress();
      // Creating a partitioner is collective: rebuild everywhere if any
      // rank's ghost set changed.
      const bool changed = !partitioner || partitioner->ghost_indices() != ghosts;
      if (Utilities::MPI::max(changed ? 1 : 0, view.communicator) > 0)
        {
          partitioner =
            std::make_shared<Utilities::MPI::Partitioner>(owned, ghosts, view.communicator);
          position.reinit(partitioner);
          velocity.reinit(partitioner);
          mass.reinit(partitioner);
          force_buffer.reinit(partitioner);
          if (parameters.release_without_push)
            acceleration.reinit(partitioner);
          if (parameters.kinematic)
            {
              predicted.reinit(partitioner);
              correction.reinit(partitioner);
              constraints.reinit(partitioner);
            }
        }
    }


    void
    NodeToSurface::gather_nodal_values(const bool with_mass)
    {
      // Every owned node that a face or a slave needs is a surface node.
      for (const unsigned int i : view.surface->owned_nodes)
        for (unsigned int d = 0; d < 3; ++d)
          {
            position.local_element(i + d) =
              view.reference_position->local_element(i + d) + view.displacement->local_element(i + d);
            velocity.local_element(i + d) = view.velocity->local_element(i + d);
            if (with_mass)
              mass.local_element(i + d) = view.mass->local_element(i + d);
          }
      position.update_ghost_values();
      velocity.update_ghost_values();
      if (with_mass)
        mass.update_ghost_values();
    }


    void
    NodeToSurface::search()
    {
      exchange_faces();
      gather_nodal_values(true);

      // Bucket grid over the faces' boxes grown by the reach (margin plus
      // the deepest penetration the face accepts); a slave's candidates are
      // the faces listed in its bucket whose grown box holds it and that lie
      // within that reach in front of or behind it.
      std::vector<unsigned int> all_faces(faces.size()); // a search needs every plane
      std::iota(all_faces.begin(), all_faces.end(), 0u);
      update_planes(all_faces);
      std::vector<Box>          boxes(faces.size(), empty_box());
      std::vector<unsigned int> face_bodies(faces.size());
      for (unsigned int k = 0; k < faces.size(); ++k)
        {
          for (unsigned int a = 0; a < 4; ++a)
            extend(boxes[k], &position.local_element(faces[k].nodes[a]));
          const double reach = margin + parameters.max_penetration_factor * planes[k].size;
          for (unsigned int d = 0; d < 3; ++d)
            boxes[k][d] -= reach, boxes[k][d + 3] += reach;
          face_bodies[k] = faces[k].source.body;
        }
      std::vector<const double *> slave_positions(slaves.size());
      for (unsigned int s = 0; s < slaves.size(); ++s)
        slave_positions[s] = &position.local_element(slaves[s]);
      std::vector<unsigned int> reachable_faces;
      std::vector<bool>         reachable_slaves;
      reachable_pairs(boxes, face_bodies, slave_positions, slave_bodies, view.body_names.size(),
                      pairing, view.communicator, reachable_faces, reachable_slaves);

      offsets.assign(slaves.size() + 1, 0);
      candidates.clear();
      candidate_faces.clear();
      ++searches;
      moved        = 0;
      moved_before = 0;
      searched_at.resize(3 * slaves.size());
      for (unsigned int s = 0; s < slaves.size(); ++s)
        std::copy_n(slave_positions[s], 3, &searched_at[3 * s]);
      if (reachable_faces.empty() || slaves.empty())
        return;

      const BucketGrid grid = grid_over(boxes, reachable_faces);
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          offsets[s + 1] = candidates.size();
          if (!reachable_slaves[s])
            continue;
          const double *     x = slave_positions[s];
          const unsigned int b = grid.bucket_of(x);
          for (unsigned int q = grid.offsets[b]; q < grid.offsets[b + 1]; ++q)
            {
              const unsigned int k    = reachable_faces[grid.items[q]];
              const Face &       face = faces[k];
              bool               near = true;
              for (unsigned int d = 0; d < 3; ++d)
                near = near && x[d] >= boxes[k][d] && x[d] <= boxes[k][d + 3];
              // Faces in front count as far as faces behind: a node that
              // has entered a face is outside the body if a face of it lies
              // nearer in front (entered_face()), e.g. a node in front of a
              // thin plate is also behind the plate's far face.
              const double reach = margin + parameters.max_penetration_factor * planes[k].size;
              if (!near || !pairing(slave_bodies[s], face.source.body) ||
                  !planes[k].may_touch(x, reach, reach, margin) ||
                  std::find(face.source.cell_nodes.begin(), face.source.cell_nodes.end(),
                            slave_dofs[s]) != face.source.cell_nodes.end())
                continue;
              candidates.push_back(k);
            }
          offsets[s + 1] = candidates.size();
        }
      candidate_faces = candidates;
      std::sort(candidate_faces.begin(), candidate_faces.end());
      candidate_faces.erase(std::unique(candidate_faces.begin(), candidate_faces.end()),
                            candidate_faces.end());
    }


    void
    NodeToSurface::load_state(const std::vector<double> &global, const std::vector<double> &local)
    {
      AssertThrow(global.size() == 3 && local.size() == 1,
                  ExcMessage("the checkpoint holds no node-to-surface contact state"));
      // The margin was set at the last setup, in the configuration of then:
      // search again with it, then continue the count of motion since.
      margin = global[0];
      search();
      moved_before  = global[1];
      moved         = global[1];
      searches      = static_cast<unsigned int>(global[2]);
      friction_work = local[0];
    }


    double
    NodeToSurface::spring_compression(const VectorType &state) const
    {
      double moments[2] = {0, 0}; // Σ m c, Σ m
      if (!parameters.kinematic)
        for (const unsigned int i : slaves)
          {
            const double *entry = state.begin() + i;
            if (entry[1] != 0 && entry[2] < 0)
              {
                moments[0] -= view.mass->local_element(i) * entry[2];
                moments[1] += view.mass->local_element(i);
              }
          }
      Utilities::MPI::sum(moments, view.communicator, moments);
      return moments[1] > 0 ? moments[0] / moments[1] : 0.;
    }


    bool
    NodeToSurface::search_due(const double time_step)
    {
      // The largest motion of a surface node since the search, from where
      // it is, not the path of the fastest node (Σ max|v| Δt): light nodes
      // at crushed corners of the ice (one element's corner, pushed by its
      // spring) reach 20-450 m/s in changing directions. On the
      // paper-resolution FPSO run late in the crushing this searches every
      // 5.3 steps instead of 4.4. A face point moves at most as far as the
      // farthest of its nodes, so a node and a face approach by at most
      // twice the largest motion.
      double fastest = 0, farthest = 0; // squared
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          const unsigned int i = slaves[s];
          const double *     v = view.velocity->begin() + i;
          fastest              = std::max(fastest, v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          double r2            = 0;
          for (unsigned int d = 0; d < 3; ++d)
            {
              const double r = view.reference_position->local_element(i + d) +
                               view.displacement->local_element(i + d) - searched_at[3 * s + d];
              r2 += r * r;
            }
          farthest = std::max(farthest, r2);
        }
      double both[2] = {fastest, farthest};
      Utilities::MPI::max(both, view.communicator, both);
      largest_approach = 2 * std::sqrt(both[0]) * time_step;
      // The positions are those of u^{n+1}, which these forces act at.
      moved = moved_before + std::sqrt(both[1]);
      return 2 * moved > margin;
    }


    double
    NodeToSurface::spring_depth(const double gap, const double vn, const double dt,
                                const double size, double *state)
    {
      // Penetration offset (as LS-DYNA's IGNORE option): a node that is
      // found behind a face deeper than its approach in this step could
      // have brought it -- a face exposed by erosion across it, a crushed
      // neighbourhood -- is only held against going deeper, and the offset
      // follows it out; a penalty spring at full depth would instead inject
      // ½ k g² of energy. The same holds when a node in contact changes
      // faces and its gap jumps (doc/formulation.md, "Sliding across face
      // edges"): the spring keeps the depth it had, so that its force stays
      // continuous. state = offset, in-contact flag, depth of the last step.
      const double approach = 2 * std::abs(vn) * dt + 1e-9 * size;
      double       offset   = state[0];
      if (state[1] == 0)
        offset = gap < -approach ? gap : 0.;
      else if (std::abs(gap - (state[0] + state[2])) > approach)
        offset = std::min(0., gap - state[2]);
      offset   = std::min(0., std::max(offset, gap));
      state[0] = offset;
      state[1] = 1;
      state[2] = gap - offset;
      return state[2];
    }


    ContactTotals
    NodeToSurface::compute_forces(const Step &step, NodalHistory &history, VectorType &force)
    {
      const double dt = step.time_step;
      if (search_due(dt))
        search();
      else
        {
          gather_nodal_values(false);
          update_planes(candidate_faces);
        }

      ContactTotals totals;
      // Kinematic contact acts on the velocities instead (correct_velocities()).
      if (parameters.kinematic)
        return totals;
      if (parameters.release_without_push)
        gather_accelerations(force);
      force_buffer = 0.;
      for (unsigned int s = 0; s < slaves.size(); ++s)
        {
          const unsigned int i = slaves[s];
          Projection         contact_point;
          double *history_entry = &history.state.local_element(i); // see spring_depth()
          const double last_gap = history_entry[0] + history_entry[2];
          const int    chosen   = entered_face(s, contact_point, nullptr, history_entry[1] != 0 && history_entry[0] == 0 ? &last_gap : nullptr);
          if (chosen < 0)
            {
              history_entry[0] = history_entry[1] = history_entry[2] = 0;
              continue;
            }

          double f[3];
          if (!pair_force(s, chosen, contact_point, dt, history_entry, f))
            continue;
          const Face &face = faces[chosen];
          for (unsigned int d = 0; d < 3; ++d)
            {
              force_buffer.local_element(i + d) += f[d];
              for (unsigned int a = 0; a < 4; ++a)
                force_buffer.local_element(face.nodes[a] + d) -= contact_point.N[a] * f[d];
            }
          ++totals.n_contact_nodes;
        }
      force_buffer.compress(VectorOperation::add);

      // Trapezoidal work of the forces over the step that led to u^{n+1}:
      // what the bodies lose is what the interface stores or dissipates.
      for (const unsigned int i : view.surface->owned_nodes)
        for (unsigned int d = 0; d < 3; ++d)
          {
            const double f_new = force_buffer.local_element(i + d);
            const double f_old = history.force.local_element(i + d);
            if (f_new == 0 && f_old == 0)
              continue;
            totals.contact_work -= 0.5 * (f_old + f_new) * dt * view.velocity->local_element(i + d);
            history.force.local_element(i + d) = f_new;
            force.local_element(i + d) += f_new;
          }
      return totals;
    }


    void
    NodeToSurface::gather_accelerations(const VectorType &force)
    {
      // A rigid body's nodes keep their prescribed velocity.
      for (unsigned int k = 0; k < view.surface->owned_nodes.size(); ++k)
        {
          const unsigned int i     = view.surface->owned_nodes[k];
          const bool         rigid = view.body_is_rigid[view.surface->owned_node_bodies[k]];
          for (unsigned int d = 0; d < 3; ++d)
            acceleration.local_element(i + d) =
              rigid ? 0. : force.local_element(i + d) / view.mass->local_element(i + d);
        }
      acceleration.update_ghost_values();
    }


    bool
    NodeToSurface::pair_force(const unsigned int s, const unsigned int chosen, const Projection &contact_point,
                              const double dt, double *history_entry, double (&f)[3])
    {
      const unsigned int i  = slaves[s];
      const double       mu = contact.friction_coefficient;
      const Face &  face      = faces[chosen];
      const double *n         = contact_point.normal;
      const double *v_node    = &velocity.local_element(i);
      double        face_mass = 0, v_rel[3] = {v_node[0], v_node[1], v_node[2]}, vn = 0;
      for (unsigned int a = 0; a < 4; ++a)
        {
          face_mass += contact_point.N[a] * mass.local_element(face.nodes[a]);
          for (unsigned int d = 0; d < 3; ++d)
            v_rel[d] -= contact_point.N[a] * velocity.local_element(face.nodes[a] + d);
        }
      for (unsigned int d = 0; d < 3; ++d)
        vn += v_rel[d] * n[d];

      const double depth = spring_depth(contact_point.gap, vn, dt, planes[chosen].size, history_entry);
      if (!(depth < 0))
        return false;

      const double m_node  = mass.local_element(i);
      const double k       = contact.penalty_scale * std::min(m_node, face_mass) / (dt * dt);
      const double reduced = m_node * face_mass / (m_node + face_mass);
      // Spring and dashpot 2 ξ sqrt(k m_red) against the relative
      // normal velocity (LS-DYNA's VDC), at most ½ m_red / Δt, which
      // would stop the relative normal motion within two steps: a pair
      // is seen from both sides (two passes), and an explicit dashpot
      // of more than m_red / Δt per side overshoots. The pair never pulls.
      const double dashpot = std::min(2 * contact.damping * std::sqrt(k * reduced), 0.5 * reduced / dt);
      double fn = std::max(0., -k * depth - dashpot * vn);
      if (parameters.release_without_push)
        {
          // The relative normal velocity the pair would reach at the end of
          // the step without contact; the force that stops it, shared by
          // the two passes that see the pair (½), bounds the springs: they
          // stop an approach, and never throw the bodies apart.
          double an = 0;
          for (unsigned int d = 0; d < 3; ++d)
            {
              double a_rel = acceleration.local_element(i + d);
              for (unsigned int a = 0; a < 4; ++a)
                a_rel -= contact_point.N[a] * acceleration.local_element(face.nodes[a] + d);
              an += a_rel * n[d];
            }
          const double approach = -(vn + dt * an);
          fn                    = std::min(fn, 0.5 * reduced * std::max(0., approach) / dt);
        }
      double vt[3], slip = 0;
      for (unsigned int d = 0; d < 3; ++d)
        {
          vt[d] = v_rel[d] - vn * n[d];
          slip += vt[d] * vt[d];
        }
      slip = std::sqrt(slip);
      // Coulomb, at most the force that ends the relative sliding in
      // this step (reduced mass of node and face point; ½ for safety
      // when several pairs act on one node).
      const double friction = slip > 0 ? std::min(mu * fn, 0.5 * reduced * slip / dt) : 0.;
      for (unsigned int d = 0; d < 3; ++d)
        f[d] = fn * n[d] - (slip > 0 ? friction * vt[d] / slip : 0.);
      friction_work += friction * slip * dt;
      return true;
    }
  } // namespace Contact
} // namespace IceImpact
