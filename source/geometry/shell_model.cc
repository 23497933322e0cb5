#include <ice_impact/geometry/shell_model.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace IceImpact
{
  namespace Geometry
  {
    using namespace dealii;

    namespace
    {
      using EdgeKey = std::pair<unsigned int, unsigned int>;

      EdgeKey
      key(const unsigned int a, const unsigned int b)
      {
        return {std::min(a, b), std::max(a, b)};
      }

      /** The unit normal of a shell: its diagonals' cross product (counter-clockwise corners). */
      Tensor<1, 3>
      shell_normal(const std::vector<Point<3>> &x, const std::array<unsigned int, 4> &v)
      {
        const Tensor<1, 3> n = cross_product_3d(x[v[2]] - x[v[0]], x[v[3]] - x[v[1]]);
        return n / n.norm();
      }

      Point<3>
      centroid(const std::vector<Point<3>> &x, const std::array<unsigned int, 4> &v)
      {
        return Point<3>((x[v[0]] + x[v[1]] + x[v[2]] + x[v[3]]) / 4);
      }

      /**
       * A joint along an edge of three or four shells: a T-joint (two
       * shells continue one plate, the third stands on it at right angles)
       * or a cross-joint (two plates crossing at right angles). The
       * coplanar pairs on either side of the edge are the plates that
       * continue through it; the through plate, whose strip of cells fills
       * the joint, is the first pair (at a cross-joint the pair of the part
       * named first).
       */
      struct JointEdge
      {
        unsigned int                                          a, b;
        std::vector<std::pair<unsigned int, unsigned int>>   pairs;
        std::vector<unsigned int>                             shells;
      };

      std::string
      number(const ShellModel &model, const unsigned int s)
      {
        return std::to_string(model.shells[s].file_number);
      }

      /** The shells around each edge, and the joints among the edges. */
      std::pair<std::map<EdgeKey, std::vector<unsigned int>>, std::vector<JointEdge>>
      edges_and_joints(const ShellModel &model)
      {
        const std::string                            &file = model.file;
        const auto                                   &x    = model.vertices;
        std::map<EdgeKey, std::vector<unsigned int>> edge_shells;
        for (unsigned int s = 0; s < model.shells.size(); ++s)
          for (unsigned int i = 0; i < 4; ++i)
            edge_shells[key(model.shells[s].vertices[i], model.shells[s].vertices[(i + 1) % 4])].push_back(s);
        std::vector<JointEdge> joints;
        for (const auto &[edge, list] : edge_shells)
          {
            if (list.size() <= 2)
              continue;
            std::string names;
            for (const unsigned int s : list)
              names += (names.empty() ? "" : ", ") + number(model, s);
            if (list.size() > 4)
              throw MeshFileError("mesh file '" + file + "': the edge of shells " + names +
                                  " joins more than two plates: not extruded");
            const Tensor<1, 3> e = (x[edge.second] - x[edge.first]) / (x[edge.second] - x[edge.first]).norm();
            JointEdge          joint{edge.first, edge.second, {}, list};
            std::vector<bool>  paired(list.size(), false);
            for (unsigned int i = 0; i < list.size(); ++i)
              for (unsigned int j = i + 1; j < list.size(); ++j)
                {
                  const auto        &vi = model.shells[list[i]].vertices, &vj = model.shells[list[j]].vertices;
                  const Tensor<1, 3> ni = shell_normal(x, vi), nj = shell_normal(x, vj);
                  const Tensor<1, 3> m  = cross_product_3d(ni, e);
                  if (paired[i] || paired[j] || std::abs(ni * nj) < 1 - 1e-9 ||
                      ((centroid(x, vi) - x[edge.first]) * m) * ((centroid(x, vj) - x[edge.first]) * m) >= 0)
                    continue;
                  paired[i] = paired[j] = true;
                  joint.pairs.push_back({list[i], list[j]});
                }
            if (joint.pairs.empty() || (list.size() == 4 && joint.pairs.size() != 2))
              throw MeshFileError("mesh file '" + file + "': at the edge of shells " + names +
                                  " no two shells continue one plate across it: not a T- or cross-joint");
            // The through plate: at a cross-joint, the pair of the part named first.
            if (joint.pairs.size() == 2 &&
                model.shells[joint.pairs[1].first].part < model.shells[joint.pairs[0].first].part)
              std::swap(joint.pairs[0], joint.pairs[1]);
            const Tensor<1, 3> n0 = shell_normal(x, model.shells[joint.pairs[0].first].vertices);
            for (const unsigned int s : list)
              {
                const double c = std::abs(shell_normal(x, model.shells[s].vertices) * n0);
                if (c > 1e-6 && c < 1 - 1e-9)
                  throw MeshFileError("mesh file '" + file + "': shell " + number(model, s) +
                                      " meets the plate of shells " + number(model, joint.pairs[0].first) +
                                      " and " + number(model, joint.pairs[0].second) +
                                      " at an angle: only joints at right angles are extruded");
              }
            joints.push_back(joint);
          }
        return {edge_shells, joints};
      }

      /**
       * Orient the shells of each plate alike: across every edge of two
       * shells, and across a T-joint between the through plate's two, the
       * neighbours run the edge in opposite directions. Each piece keeps
       * the orientation of its first shell (in the file's order); an
       * attached member is a piece of its own.
       */
      std::vector<std::array<unsigned int, 4>>
      oriented(const ShellModel &model, const std::map<EdgeKey, std::vector<unsigned int>> &edge_shells,
               const std::vector<JointEdge> &joints)
      {
        std::map<EdgeKey, std::vector<unsigned int>> neighbours;
        for (const auto &[edge, list] : edge_shells)
          if (list.size() == 2)
            neighbours[edge] = list;
        for (const JointEdge &joint : joints)
          for (const auto &[i, j] : joint.pairs)
            {
              auto &list = neighbours[key(joint.a, joint.b)];
              list.push_back(i);
              list.push_back(j);
            }

        std::vector<std::array<unsigned int, 4>> corners(model.shells.size());
        std::vector<bool>                        seen(model.shells.size(), false);
        const auto runs = [&](const unsigned int s, const unsigned int a, const unsigned int b) {
          for (unsigned int i = 0; i < 4; ++i)
            if (corners[s][i] == a && corners[s][(i + 1) % 4] == b)
              return true;
          return false;
        };
        for (unsigned int first = 0; first < model.shells.size(); ++first)
          {
            if (seen[first])
              continue;
            seen[first]    = true;
            corners[first] = model.shells[first].vertices;
            std::deque<unsigned int> queue{first};
            while (!queue.empty())
              {
                const unsigned int s = queue.front();
                queue.pop_front();
                for (unsigned int i = 0; i < 4; ++i)
                  {
                    const unsigned int a = corners[s][i], b = corners[s][(i + 1) % 4];
                    const auto         list = neighbours.find(key(a, b));
                    // (An attached member is no neighbour of the plate it stands on.)
                    if (list == neighbours.end() ||
                        std::find(list->second.begin(), list->second.end(), s) == list->second.end())
                      continue;
                    // The shell across the edge: in a list of pairs, s's partner.
                    const auto         at   = std::find(list->second.begin(), list->second.end(), s);
                    const std::size_t  k    = at - list->second.begin();
                    for (const unsigned int t : {list->second[k ^ 1]})
                      {
                        if (!seen[t])
                          {
                            const auto &v = model.shells[t].vertices;
                            corners[t]    = v;
                            seen[t]       = true;
                            if (runs(t, a, b))
                              corners[t] = {v[0], v[3], v[2], v[1]};
                            queue.push_back(t);
                          }
                        else if (runs(t, a, b))
                          throw MeshFileError("mesh file '" + model.file + "': the shells around shell " +
                                              number(model, t) + " cannot be oriented alike (a one-sided surface)");
                      }
                  }
              }
          }
        return corners;
      }

      /**
       * A direction in which a node is split into the faces of a plate: the
       * plate's normal d and its two faces along it (w[0] < w[1]). At a
       * joint the plates' normals are the node's directions; a direction
       * also continues through a plate that a joint cuts (below).
       */
      struct Direction
      {
        Tensor<1, 3> d;
        double       w[2];
      };

      /** The faces of shell @p s's plate along its normal, oriented along @p d. */
      Direction
      plate_direction(const Tensor<1, 3> &n, const double t, const double o, const Tensor<1, 3> &d)
      {
        const double sign = n * d > 0 ? 1 : -1;
        const double a = (-0.5 - o) * t * sign, b = (0.5 - o) * t * sign;
        return {d, {std::min(a, b), std::max(a, b)}};
      }
      /**
       * The steps of ShellModel::extrude(), on the shells oriented alike:
       * split the joints' nodes, place the vertices, then the shells' cells,
       * the joints' strips and crossing boxes, and the tagged edges' faces.
       */
      class Extrusion
      {
      public:
        Extrusion(const ShellModel &model, const types::boundary_id upper_id, const types::boundary_id lower_id)
          : model(model)
          , x(model.vertices)
          , upper_id(upper_id)
          , lower_id(lower_id)
        {
          std::tie(edge_shells, joints) = edges_and_joints(model);
          corners                       = oriented(model, edge_shells, joints);
          shell_n.resize(model.shells.size());
          node_shells.resize(x.size());
          for (unsigned int s = 0; s < model.shells.size(); ++s)
            {
              shell_n[s] = shell_normal(x, corners[s]);
              for (const unsigned int v : corners[s])
                node_shells[v].push_back(s);
            }
          mesh.file       = model.file;
          mesh.part_names = model.part_names;
        }

        ImportedMesh
        run()
        {
          split_joint_nodes();
          place_plain_nodes();
          make_vertices();
          shell_cells();
          strip_cells();
          crossing_cells();
          edge_faces();
          mesh.boundary_names = {std::to_string(upper_id) + " (upper faces)",
                                 std::to_string(lower_id) + " (lower faces)"};
          mesh.boundary_names.insert(mesh.boundary_names.end(), model.edge_names.begin(), model.edge_names.end());
          return std::move(mesh);
        }

      private:
        double
        t_of(const unsigned int s) const
        {
          return model.part_thickness[model.shells[s].part];
        }

        double
        o_of(const unsigned int s) const
        {
          return model.part_offset[model.shells[s].part];
        }

        [[noreturn]] void
        fail(const unsigned int s, const std::string &what) const
        {
          throw MeshFileError("mesh file '" + model.file + "': " + what.substr(0, what.find('@')) + number(model, s) +
                              what.substr(what.find('@') + 1));
        }

        /** Add @p direction to node v's (false if it has it already); shell @p s for messages. */
        bool
        add_direction(const unsigned int v, const Direction &direction, const unsigned int s)
        {
          auto &list = split[v];
          for (const Direction &d : list)
            if (std::abs(d.d * direction.d) > 1 - 1e-9)
              {
                const double sign = d.d * direction.d > 0 ? 1 : -1;
                const double w0 = sign > 0 ? direction.w[0] : -direction.w[1],
                             w1 = sign > 0 ? direction.w[1] : -direction.w[0];
                if (std::abs(w0 - d.w[0]) > 1e-9 || std::abs(w1 - d.w[1]) > 1e-9)
                  fail(s, "at shell @ plates of different thickness or offset meet at a joint, in one plane");
                return false;
              }
            else if (std::abs(d.d * direction.d) > 1e-6)
              fail(s, "at shell @ plates meet at a joint at an angle other than 90 degrees");
          if (list.size() == 3)
            fail(s, "more than three directions meet at shell @");
          list.push_back(direction);
          return true;
        }

        /** Node v split by the plates of all its shells. */
        void
        split_by_own_plates(const unsigned int v)
        {
          for (const unsigned int s : node_shells[v])
            {
              const Direction d = plate_direction(shell_n[s], t_of(s), o_of(s), shell_n[s]);
              if (add_direction(v, d, s))
                queue.push_back({v, d});
            }
        }

        /**
         * The split nodes and their directions: at a joint's nodes the
         * normals of the plates there (at right angles), each with its faces.
         * A joint cuts the plates it crosses: where the plates on either
         * side of a plate's mesh line are those of a direction (the line at
         * right angles to it), the split runs on along the line, through the
         * plate to its free edges, as the grid lines of the generated
         * segment do.
         */
        void
        split_joint_nodes()
        {
          for (const JointEdge &joint : joints)
            {
              for (const unsigned int v : {joint.a, joint.b})
                if (!split.count(v))
                  split_by_own_plates(v);
              strips.push_back({key(joint.a, joint.b), joint.pairs[0].first});
              strip_edges.insert(key(joint.a, joint.b));
            }
          while (!queue.empty())
            {
              const auto [v, direction] = queue.front();
              queue.pop_front();
              for (const unsigned int s : node_shells[v])
                for (unsigned int i = 0; i < 4; ++i)
                  {
                    const unsigned int a = corners[s][i], b = corners[s][(i + 1) % 4];
                    if ((a == v || b == v) && cut_by(a == v ? b : a, v, direction))
                      {
                        const unsigned int u = a == v ? b : a;
                        strips.push_back({key(a, b), edge_shells.at(key(a, b))[0]});
                        strip_edges.insert(key(a, b));
                        if (!split.count(u))
                          split_by_own_plates(u);
                        if (add_direction(u, direction, edge_shells.at(key(a, b))[0]))
                          queue.push_back({u, direction});
                      }
                  }
            }
        }

        /** Whether the split @p direction of node v runs on along the mesh line to u. */
        bool
        cut_by(const unsigned int u, const unsigned int v, const Direction &direction) const
        {
          const auto &list = edge_shells.at(key(u, v));
          if (list.size() != 2 || strip_edges.count(key(u, v)))
            return false;
          const unsigned int s1 = list[0], s2 = list[1];
          const Tensor<1, 3> e  = x[u] - x[v];
          return std::abs(shell_n[s1] * direction.d) <= 1e-6 && std::abs(shell_n[s2] * direction.d) <= 1e-6 &&
                 std::abs(e * direction.d) <= 1e-9 * e.norm() &&
                 ((centroid(x, corners[s1]) - x[v]) * direction.d) * ((centroid(x, corners[s2]) - x[v]) * direction.d) <
                   0;
        }

        /** Plain nodes: the mean of their shells' normals, thicknesses, offsets. */
        void
        place_plain_nodes()
        {
          const std::size_t n = x.size();
          normal.assign(n, Tensor<1, 3>());
          thickness.assign(n, 0);
          offset.assign(n, 0);
          stretch.assign(n, 1);
          for (std::size_t v = 0; v < n; ++v)
            if (!split.count(v) && !node_shells[v].empty())
              {
                for (const unsigned int s : node_shells[v])
                  {
                    normal[v] += shell_n[s];
                    thickness[v] += t_of(s);
                    offset[v] += o_of(s);
                  }
                normal[v] /= normal[v].norm();
                thickness[v] /= node_shells[v].size();
                offset[v] /= node_shells[v].size();
                // The thickness across a fold: the node moves along the mean
                // normal by 1 / cos(θ/2) of it, θ the fold's angle, so that
                // each shell's plate keeps its thickness normal to itself.
                for (const unsigned int s : node_shells[v])
                  {
                    const double c = normal[v] * shell_n[s];
                    if (c < 0.5)
                      fail(s, "the shells at shell @ fold by more than 120 degrees: too sharp a fold for one "
                              "normal per node");
                    stretch[v] = std::max(stretch[v], 1 / c);
                  }
              }
        }

        /**
         * Two vertices per plain node (lower, upper); 2^K per split node of
         * K directions, vertex bits b_k = 0 on the face w[0] of direction k.
         */
        void
        make_vertices()
        {
          base.resize(x.size());
          for (std::size_t v = 0; v < x.size(); ++v)
            {
              base[v]         = mesh.vertices.size();
              const auto node = split.find(v);
              if (node == split.end())
                {
                  const Tensor<1, 3> d = normal[v] * (stretch[v] * thickness[v]);
                  mesh.vertices.push_back(x[v] + d * (-0.5 - offset[v]));
                  mesh.vertices.push_back(x[v] + d * (0.5 - offset[v]));
                }
              else
                {
                  const auto &dirs = node->second;
                  for (unsigned int bits = 0; bits < (1u << dirs.size()); ++bits)
                    {
                      Point<3> y = x[v];
                      for (unsigned int k = 0; k < dirs.size(); ++k)
                        y += dirs[k].w[(bits >> k) & 1] * dirs[k].d;
                      mesh.vertices.push_back(y);
                    }
                }
            }
        }

        /**
         * The vertex of split node v on the side of a point y, or, along the
         * direction @p own, on face @p face (-1 lower, +1 upper); shell @p s
         * for messages.
         */
        unsigned int
        vertex_towards(const unsigned int v, const Point<3> &y, const Tensor<1, 3> &own, const int face,
                       const unsigned int s) const
        {
          const auto  &dirs = split.at(v);
          unsigned int bits = 0;
          for (unsigned int k = 0; k < dirs.size(); ++k)
            {
              unsigned int bit;
              if (std::abs(own * dirs[k].d) > 0.5)
                bit = (own * dirs[k].d > 0) == (face > 0) ? 1 : 0;
              else
                {
                  const double side = (y - x[v]) * dirs[k].d;
                  if (std::abs(side) < 1e-9)
                    fail(s, "shell @ lies on neither side of a joint's plate at one of its corners");
                  bit = side > 0 ? 1 : 0;
                }
              bits |= bit << k;
            }
          return base[v] + bits;
        }

        /** The lower and upper vertex of shell s at its corner v. */
        std::pair<unsigned int, unsigned int>
        ends(const unsigned int s, const unsigned int v) const
        {
          if (!split.count(v))
            return {base[v], base[v] + 1};
          const Point<3> c = centroid(x, corners[s]);
          return {vertex_towards(v, c, shell_n[s], -1, s), vertex_towards(v, c, shell_n[s], +1, s)};
        }

        /** One hexahedron per shell, its lower and upper faces tagged. */
        void
        shell_cells()
        {
          // Corners counter-clockwise at the bottom, then the top: to
          // deal.II's lexicographic order.
          static constexpr unsigned int lexicographic[4] = {0, 1, 3, 2};
          for (unsigned int s = 0; s < model.shells.size(); ++s)
            {
              ImportedMesh::Cell         cell;
              ImportedMesh::BoundaryFace lower, upper;
              for (unsigned int i = 0; i < 4; ++i)
                {
                  const auto [l, u]    = ends(s, corners[s][lexicographic[i]]);
                  cell.vertices[i]     = l;
                  cell.vertices[i + 4] = u;
                  lower.vertices[i]    = ends(s, corners[s][i]).first;
                  upper.vertices[i]    = ends(s, corners[s][i]).second;
                }
              cell.part        = model.shells[s].part;
              cell.file_number = model.shells[s].file_number;
              mesh.cells.push_back(cell);
              lower.id = lower_id;
              upper.id = upper_id;
              mesh.boundary_faces.push_back(lower);
              mesh.boundary_faces.push_back(upper);
            }
        }

        /**
         * A cell from corner vertices vertex(i, j, k), i, j, k in {0, 1},
         * oriented positively, in the part of @p part_shell, its faces along
         * that shell's normal tagged as the plate's faces.
         */
        void
        add_cell(const std::function<unsigned int(unsigned int, unsigned int, unsigned int)> &vertex,
                 const unsigned int                                                           part_shell)
        {
          ImportedMesh::Cell cell;
          for (unsigned int k = 0; k < 2; ++k)
            for (unsigned int j = 0; j < 2; ++j)
              for (unsigned int i = 0; i < 2; ++i)
                cell.vertices[i + 2 * j + 4 * k] = vertex(i, j, k);
          const auto &y = mesh.vertices;
          auto       &c = cell.vertices;
          if (cross_product_3d(y[c[1]] - y[c[0]], y[c[2]] - y[c[0]]) * (y[c[4]] - y[c[0]]) < 0)
            for (unsigned int k = 0; k < 2; ++k)
              {
                std::swap(c[4 * k], c[4 * k + 1]);
                std::swap(c[4 * k + 2], c[4 * k + 3]);
              }
          cell.part        = model.shells[part_shell].part;
          cell.file_number = model.shells[part_shell].file_number;
          mesh.cells.push_back(cell);
          // Its six faces; those on the body's surface get the plate's face ids.
          static constexpr unsigned int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                       {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
          Point<3> middle;
          for (const unsigned int v : c)
            middle += y[v] / 8.;
          const Tensor<1, 3> n_part = shell_n[part_shell];
          for (const auto &f : faces)
            {
              const Point<3>     centre = (y[c[f[0]]] + y[c[f[1]]] + y[c[f[2]]] + y[c[f[3]]]) / 4;
              const Tensor<1, 3> out    = centre - middle;
              if (std::abs(out * n_part) >= 0.5 * out.norm())
                mesh.boundary_faces.push_back({{c[f[0]], c[f[1]], c[f[2]], c[f[3]]}, out * n_part > 0 ? upper_id : lower_id});
            }
        }

        /**
         * The strips: along each joint edge and each edge a joint's split
         * runs through, a cell of the plate there between the two split nodes.
         */
        void
        strip_cells()
        {
          for (const auto &[edge, part_shell] : strips)
            {
              const unsigned int        a = edge.first, b = edge.second;
              const Tensor<1, 3>        e = x[b] - x[a];
              std::vector<Tensor<1, 3>> across;
              for (const Direction &d : split.at(a))
                if (std::abs(d.d * e) < 0.5 * e.norm())
                  across.push_back(d.d);
              if (across.size() != 2)
                fail(part_shell, "the joint at shell @ is not split in two directions across its line");
              // vertex_towards() with a point off the node along the two
              // directions across, and towards the other end along the edge.
              add_cell(
                [&](const unsigned int i, const unsigned int j, const unsigned int k) {
                  const unsigned int v = i ? b : a, w = i ? a : b;
                  const Point<3>     y = x[v] + (x[w] - x[v]) * 0.5 + (j ? 1. : -1.) * across[0] * 1e-3 * e.norm() +
                                     (k ? 1. : -1.) * across[1] * 1e-3 * e.norm();
                  return vertex_towards(v, y, Tensor<1, 3>(), 0, part_shell);
                },
                part_shell);
            }
        }

        /** Where three directions meet, the box between all their faces, in the plate of most shells there. */
        void
        crossing_cells()
        {
          for (const auto &[v, dirs] : split)
            if (dirs.size() == 3)
              {
                unsigned int most = node_shells[v][0], count = 0;
                for (const unsigned int s : node_shells[v])
                  {
                    unsigned int c = 0;
                    for (const unsigned int r : node_shells[v])
                      c += std::abs(shell_n[r] * shell_n[s]) > 0.5;
                    if (c > count)
                      count = c, most = s;
                  }
                const unsigned int first = base[v];
                add_cell([first](const unsigned int i, const unsigned int j,
                                 const unsigned int k) { return first + i + 2 * j + 4 * k; },
                         most);
              }
        }

        /** Tagged edges: the faces through the thickness of the shells at them. */
        void
        edge_faces()
        {
          for (const ShellModel::Edge &edge : model.edges)
            {
              const auto list = edge_shells.find(key(edge.vertices[0], edge.vertices[1]));
              if (list == edge_shells.end())
                continue;
              for (const unsigned int s : list->second)
                {
                  const auto [la, ua] = ends(s, edge.vertices[0]);
                  const auto [lb, ub] = ends(s, edge.vertices[1]);
                  mesh.boundary_faces.push_back({{la, lb, ub, ua}, edge.id});
                }
            }
        }

        const ShellModel                             &model;
        const std::vector<Point<3>>                  &x;
        const types::boundary_id                      upper_id, lower_id;
        std::map<EdgeKey, std::vector<unsigned int>>  edge_shells;
        std::vector<JointEdge>                        joints;
        std::vector<std::array<unsigned int, 4>>      corners;
        std::vector<Tensor<1, 3>>                     shell_n;
        std::vector<std::vector<unsigned int>>        node_shells;
        std::map<unsigned int, std::vector<Direction>> split;
        std::deque<std::pair<unsigned int, Direction>> queue;
        std::vector<std::pair<EdgeKey, unsigned int>> strips; // edge, shell whose part fills it
        std::set<EdgeKey>                             strip_edges;
        std::vector<Tensor<1, 3>>                     normal;
        std::vector<double>                           thickness, offset, stretch;
        std::vector<unsigned int>                     base;
        ImportedMesh                                  mesh;
      };
    } // namespace


    ImportedMesh
    ShellModel::extrude(const types::boundary_id upper_id, const types::boundary_id lower_id) const
    {
      for (std::size_t p = 0; p < part_names.size(); ++p)
        if (!(part_thickness[p] > 0))
          throw MeshFileError("mesh file '" + file + "': the part '" + part_names[p] +
                              "' has no thickness (give it in 'Thicknesses')");
      return Extrusion(*this, upper_id, lower_id).run();
    }


    std::string
    ShellModel::summary() const
    {
      std::vector<unsigned long> count(part_names.size(), 0);
      for (const Shell &shell : shells)
        ++count[shell.part];
      std::ostringstream text;
      text << "shell model '" << file << "': " << shells.size() << " shells extruded to solid shells, parts";
      for (std::size_t p = 0; p < part_names.size(); ++p)
        {
          text << (p ? ", " : " ") << part_names[p] << " (" << count[p] << ", t = " << part_thickness[p] * 1e3
               << " mm";
          if (part_offset[p] != 0)
            text << ", offset " << part_offset[p] << " t";
          text << ")";
        }
      return text.str();
    }
  } // namespace Geometry
} // namespace IceImpact
