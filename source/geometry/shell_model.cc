#include <ice_impact/geometry/shell_model.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <sstream>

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
    } // namespace


    ImportedMesh
    ShellModel::extrude(const types::boundary_id upper_id, const types::boundary_id lower_id) const
    {
      for (std::size_t p = 0; p < part_names.size(); ++p)
        if (!(part_thickness[p] > 0))
          throw MeshFileError("mesh file '" + file + "': the part '" + part_names[p] +
                              "' has no thickness (give it in 'Thicknesses')");
      const auto [edge_shells, joints] = edges_and_joints(*this);
      const auto corners               = oriented(*this, edge_shells, joints);
      const auto t_of = [&](const unsigned int s) { return part_thickness[shells[s].part]; };
      const auto o_of = [&](const unsigned int s) { return part_offset[shells[s].part]; };
      const std::size_t n = vertices.size();
      std::vector<Tensor<1, 3>> shell_n(shells.size());
      for (unsigned int s = 0; s < shells.size(); ++s)
        shell_n[s] = shell_normal(vertices, corners[s]);
      std::vector<std::vector<unsigned int>> node_shells(n);
      for (unsigned int s = 0; s < shells.size(); ++s)
        for (const unsigned int v : corners[s])
          node_shells[v].push_back(s);

      // The split nodes and their directions: at a joint's nodes the normals
      // of the plates there (at right angles), each with its faces.
      std::map<unsigned int, std::vector<Direction>> split;
      const auto add_direction = [&](const unsigned int v, const Direction &direction, const unsigned int s) {
        auto &list = split[v];
        for (const Direction &d : list)
          if (std::abs(d.d * direction.d) > 1 - 1e-9)
            {
              const double sign = d.d * direction.d > 0 ? 1 : -1;
              const double w0 = sign > 0 ? direction.w[0] : -direction.w[1],
                           w1 = sign > 0 ? direction.w[1] : -direction.w[0];
              if (std::abs(w0 - d.w[0]) > 1e-9 || std::abs(w1 - d.w[1]) > 1e-9)
                throw MeshFileError("mesh file '" + file + "': at shell " + number(*this, s) +
                                    " plates of different thickness or offset meet at a joint, in one plane");
              return false;
            }
            else if (std::abs(d.d * direction.d) > 1e-6)
              throw MeshFileError("mesh file '" + file + "': at shell " + number(*this, s) +
                                  " plates meet at a joint at an angle other than 90 degrees");
        if (list.size() == 3)
          throw MeshFileError("mesh file '" + file + "': more than three directions meet at shell " + number(*this, s));
        list.push_back(direction);
        return true;
      };
      std::deque<std::pair<unsigned int, Direction>> queue;
      for (const JointEdge &joint : joints)
        for (const unsigned int v : {joint.a, joint.b})
          if (!split.count(v))
            for (const unsigned int s : node_shells[v])
              {
                const Direction d = plate_direction(shell_n[s], t_of(s), o_of(s), shell_n[s]);
                if (add_direction(v, d, s))
                  queue.push_back({v, d});
              }
      // A joint cuts the plates it crosses: where the plates on either side
      // of a plate's mesh line are those of a direction (the line at right
      // angles to it), the split runs on along the line, through the plate
      // to its free edges, as the grid lines of the generated segment do.
      std::vector<std::pair<EdgeKey, unsigned int>> strips; // edge, shell whose part fills it
      std::set<EdgeKey>                             strip_edges;
      for (const JointEdge &joint : joints)
        {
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
                if (a != v && b != v)
                  continue;
                const unsigned int u = a == v ? b : a;
                const auto         list = edge_shells.find(key(a, b));
                if (list->second.size() != 2 || strip_edges.count(key(a, b)))
                  continue;
                const unsigned int s1 = list->second[0], s2 = list->second[1];
                const Tensor<1, 3> e  = vertices[u] - vertices[v];
                if (std::abs(shell_n[s1] * direction.d) > 1e-6 || std::abs(shell_n[s2] * direction.d) > 1e-6 ||
                    std::abs(e * direction.d) > 1e-9 * e.norm() ||
                    ((centroid(vertices, corners[s1]) - vertices[v]) * direction.d) *
                        ((centroid(vertices, corners[s2]) - vertices[v]) * direction.d) >=
                      0)
                  continue;
                strips.push_back({key(a, b), s1});
                strip_edges.insert(key(a, b));
                if (!split.count(u))
                  for (const unsigned int r : node_shells[u])
                    {
                      const Direction d = plate_direction(shell_n[r], t_of(r), o_of(r), shell_n[r]);
                      if (add_direction(u, d, r))
                        queue.push_back({u, d});
                    }
                if (add_direction(u, direction, s1))
                  queue.push_back({u, direction});
              }
        }

      // Plain nodes: the mean of their shells' normals, thicknesses, offsets.
      std::vector<Tensor<1, 3>> normal(n);
      std::vector<double>       thickness(n, 0), offset(n, 0), stretch(n, 1);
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
            // normal by 1 / cos(θ/2) of it, θ the fold's angle, so that each
            // shell's plate keeps its thickness normal to itself.
            for (const unsigned int s : node_shells[v])
              {
                const double c = normal[v] * shell_n[s];
                if (c < 0.5)
                  throw MeshFileError("mesh file '" + file + "': the shells at shell " + number(*this, s) +
                                      " fold by more than 120 degrees: too sharp a fold for one normal per node");
                stretch[v] = std::max(stretch[v], 1 / c);
              }
          }

      ImportedMesh mesh;
      mesh.file       = file;
      mesh.part_names = part_names;
      // Vertices: two per plain node (lower, upper); 2^K per split node of K
      // directions, vertex bits b_k = 0 on the face w[0] of direction k.
      std::vector<unsigned int> base(n);
      for (std::size_t v = 0; v < n; ++v)
        {
          base[v]         = mesh.vertices.size();
          const auto node = split.find(v);
          if (node == split.end())
            {
              const Tensor<1, 3> d = normal[v] * (stretch[v] * thickness[v]);
              mesh.vertices.push_back(vertices[v] + d * (-0.5 - offset[v]));
              mesh.vertices.push_back(vertices[v] + d * (0.5 - offset[v]));
            }
          else
            {
              const auto &dirs = node->second;
              for (unsigned int bits = 0; bits < (1u << dirs.size()); ++bits)
                {
                  Point<3> x = vertices[v];
                  for (unsigned int k = 0; k < dirs.size(); ++k)
                    x += dirs[k].w[(bits >> k) & 1] * dirs[k].d;
                  mesh.vertices.push_back(x);
                }
            }
        }
      // The vertex of node v on the side of a point y (or, along the
      // direction @p own, on face @p face).
      const auto vertex_towards = [&](const unsigned int v, const Point<3> &y, const Tensor<1, 3> &own,
                                      const int face, const unsigned int s) {
        const auto &dirs = split.at(v);
        unsigned int bits = 0;
        for (unsigned int k = 0; k < dirs.size(); ++k)
          {
            unsigned int bit;
            if (std::abs(own * dirs[k].d) > 0.5)
              bit = (own * dirs[k].d > 0) == (face > 0) ? 1 : 0;
            else
              {
                const double side = (y - vertices[v]) * dirs[k].d;
                if (std::abs(side) < 1e-9)
                  throw MeshFileError("mesh file '" + file + "': shell " + number(*this, s) +
                                      " lies on neither side of a joint's plate at one of its corners");
                bit = side > 0 ? 1 : 0;
              }
            bits |= bit << k;
          }
        return base[v] + bits;
      };
      // The lower and upper vertex of shell s at its corner v.
      const auto ends = [&](const unsigned int s, const unsigned int v) -> std::pair<unsigned int, unsigned int> {
        if (!split.count(v))
          return {base[v], base[v] + 1};
        const Point<3> c = centroid(vertices, corners[s]);
        return {vertex_towards(v, c, shell_n[s], -1, s), vertex_towards(v, c, shell_n[s], +1, s)};
      };

      // Corners counter-clockwise at the bottom, then the top: to deal.II's
      // lexicographic order.
      static constexpr unsigned int lexicographic[4] = {0, 1, 3, 2};
      for (unsigned int s = 0; s < shells.size(); ++s)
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
          cell.part        = shells[s].part;
          cell.file_number = shells[s].file_number;
          mesh.cells.push_back(cell);
          lower.id = lower_id;
          upper.id = upper_id;
          mesh.boundary_faces.push_back(lower);
          mesh.boundary_faces.push_back(upper);
        }

      // A cell from corner positions given by bits along three directions
      // (vertex(i, j, k) for i, j, k in {0, 1}), oriented positively, with
      // its faces along the plates' normals tagged as the plates' faces.
      const auto add_cell = [&](const std::function<unsigned int(unsigned int, unsigned int, unsigned int)> &vertex,
                                const unsigned int part_shell) {
        ImportedMesh::Cell cell;
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int j = 0; j < 2; ++j)
            for (unsigned int i = 0; i < 2; ++i)
              cell.vertices[i + 2 * j + 4 * k] = vertex(i, j, k);
        const auto &x = mesh.vertices;
        const auto &c = cell.vertices;
        if (cross_product_3d(x[c[1]] - x[c[0]], x[c[2]] - x[c[0]]) * (x[c[4]] - x[c[0]]) < 0)
          for (unsigned int k = 0; k < 2; ++k)
            std::swap(cell.vertices[4 * k], cell.vertices[4 * k + 1]), std::swap(cell.vertices[4 * k + 2], cell.vertices[4 * k + 3]);
        cell.part        = shells[part_shell].part;
        cell.file_number = shells[part_shell].file_number;
        mesh.cells.push_back(cell);
        // Its six faces; those on the body's surface get the plate's face ids.
        static constexpr unsigned int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                     {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
        const Tensor<1, 3> n_part = shell_n[part_shell];
        for (const auto &f : faces)
          {
            const Point<3> centre = (x[cell.vertices[f[0]]] + x[cell.vertices[f[1]]] + x[cell.vertices[f[2]]] +
                                     x[cell.vertices[f[3]]]) / 4;
            Point<3> middle;
            for (const unsigned int v : cell.vertices)
              middle += x[v] / 8.;
            const Tensor<1, 3> out = centre - middle;
            if (std::abs(out * n_part) < 0.5 * out.norm())
              continue;
            mesh.boundary_faces.push_back(
              {{cell.vertices[f[0]], cell.vertices[f[1]], cell.vertices[f[2]], cell.vertices[f[3]]},
               out * n_part > 0 ? upper_id : lower_id});
          }
      };
      // The strips: along each joint edge and each edge a joint's split runs
      // through, a cell of the plate there between the two split nodes.
      for (const auto &[edge, part_shell] : strips)
        {
          const unsigned int a = edge.first, b = edge.second;
          const Tensor<1, 3> e = vertices[b] - vertices[a];
          std::vector<Tensor<1, 3>> across;
          for (const Direction &d : split.at(a))
            if (std::abs(d.d * e) < 0.5 * e.norm())
              across.push_back(d.d);
          if (across.size() != 2)
            throw MeshFileError("mesh file '" + file + "': the joint at shell " + number(*this, part_shell) +
                                " is not split in two directions across its line");
          // vertex_towards() with a point off the node along the two
          // directions across, and towards the other end along the edge.
          add_cell(
            [&](const unsigned int i, const unsigned int j, const unsigned int k) {
              const unsigned int v = i ? b : a, w = i ? a : b;
              const Point<3>     y = vertices[v] + (vertices[w] - vertices[v]) * 0.5 +
                                 (j ? 1. : -1.) * across[0] * 1e-3 * e.norm() + (k ? 1. : -1.) * across[1] * 1e-3 * e.norm();
              return vertex_towards(v, y, Tensor<1, 3>(), 0, part_shell);
            },
            part_shell);
        }
      // Where three directions meet, the box between all their faces.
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
            add_cell([&, v = v](const unsigned int i, const unsigned int j, const unsigned int k) { return base[v] + i + 2 * j + 4 * k; },
                     most);
          }
      // Tagged edges: the faces through the thickness of the shells at them.
      for (const Edge &edge : edges)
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
      mesh.boundary_names = {std::to_string(upper_id) + " (upper faces)", std::to_string(lower_id) + " (lower faces)"};
      mesh.boundary_names.insert(mesh.boundary_names.end(), edge_names.begin(), edge_names.end());
      return mesh;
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
