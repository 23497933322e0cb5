#include <ice_impact/geometry/shell_model.h>

#include <algorithm>
#include <cmath>
#include <deque>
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
       * A T-joint along an edge of three shells: the two of the through
       * plate, in one plane on either side of the edge, and the attached
       * one (a web, a stiffener) at right angles to it.
       */
      struct JointEdge
      {
        unsigned int a, b;
        unsigned int plate[2];
        unsigned int web;
      };

      std::string
      number(const ShellModel &model, const unsigned int s)
      {
        return std::to_string(model.shells[s].file_number);
      }

      /** The shells around each edge, and the T-joints among the edges. */
      std::pair<std::map<EdgeKey, std::vector<unsigned int>>, std::vector<JointEdge>>
      edges_and_joints(const ShellModel &model)
      {
        const std::string                              &file = model.file;
        const auto                                     &x    = model.vertices;
        std::map<EdgeKey, std::vector<unsigned int>> edge_shells;
        for (unsigned int s = 0; s < model.shells.size(); ++s)
          for (unsigned int i = 0; i < 4; ++i)
            edge_shells[key(model.shells[s].vertices[i], model.shells[s].vertices[(i + 1) % 4])].push_back(s);
        std::vector<JointEdge> joints;
        for (const auto &[edge, list] : edge_shells)
          {
            if (list.size() <= 2)
              continue;
            if (list.size() > 3)
              throw MeshFileError("mesh file '" + file + "': the edge between shells " + number(model, list[0]) +
                                  ", " + number(model, list[1]) + ", " + number(model, list[2]) + " and " +
                                  number(model, list[3]) +
                                  " joins four or more plates (a cross-joint): shell models with cross-joints "
                                  "are not extruded yet; mesh the structure as hexahedra ('mesh file') or use "
                                  "the generated 'fpso side segment'");
            const Tensor<1, 3> e = (x[edge.second] - x[edge.first]) / (x[edge.second] - x[edge.first]).norm();
            bool               found = false;
            for (unsigned int k = 0; k < 3 && !found; ++k)
              {
                const unsigned int i = list[(k + 1) % 3], j = list[(k + 2) % 3], w = list[k];
                const auto        &vi = model.shells[i].vertices, &vj = model.shells[j].vertices;
                const Tensor<1, 3> ni = shell_normal(x, vi), nj = shell_normal(x, vj);
                const Tensor<1, 3> m  = cross_product_3d(ni, e);
                if (std::abs(ni * nj) < 1 - 1e-9 ||
                    ((centroid(x, vi) - x[edge.first]) * m) * ((centroid(x, vj) - x[edge.first]) * m) >= 0)
                  continue;
                if (std::abs(shell_normal(x, model.shells[w].vertices) * ni) > 1e-6)
                  throw MeshFileError("mesh file '" + file + "': shell " + number(model, w) +
                                      " meets the plate of shells " + number(model, i) + " and " +
                                      number(model, j) +
                                      " at an angle: only T-joints at right angles are extruded");
                joints.push_back({edge.first, edge.second, {i, j}, w});
                found = true;
              }
            if (!found)
              throw MeshFileError("mesh file '" + file + "': at the edge of shells " + number(model, list[0]) +
                                  ", " + number(model, list[1]) + " and " + number(model, list[2]) +
                                  " no two shells continue one plate: not a T-joint");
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
          neighbours[key(joint.a, joint.b)] = {joint.plate[0], joint.plate[1]};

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
                    for (const unsigned int t : list->second)
                      {
                        if (t == s)
                          continue;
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
       * A node on a T-joint line. The through plate gets a strip of cells as
       * wide as the attached member is thick (the joint of the generated
       * segment): the node becomes four vertices, on either side of the
       * line (w_minus, w_plus along m, in the plate) and on the plate's two
       * faces; the attached member ends on the plate's face, on the strip's
       * two vertices of that face.
       */
      struct JointNode
      {
        Tensor<1, 3>           n_plate, m;
        double                 face[2]  = {0, 0}; // the plate's lower, upper face along n_plate
        double                 width[2] = {0, 0}; // the member's faces along m: minus, plus
        unsigned int           web_face = 1;      // the plate face the member stands on: 0 lower, 1 upper
        unsigned int           web_lower_side = 0; // the side (0 minus, 1 plus) of the member's lower face
        std::set<unsigned int> plate_shells, web_shells;
        unsigned int           joint_edges = 0;
      };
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

      // The joint nodes.
      std::map<unsigned int, JointNode> joint_nodes;
      for (const JointEdge &joint : joints)
        for (const unsigned int v : {joint.a, joint.b})
          {
            JointNode         &node = joint_nodes[v];
            const Tensor<1, 3> n    = shell_normal(vertices, corners[joint.plate[0]]);
            const Tensor<1, 3> e    = (vertices[joint.b] - vertices[joint.a]) / (vertices[joint.b] - vertices[joint.a]).norm();
            const Tensor<1, 3> m    = cross_product_3d(n, e);
            if (node.joint_edges++ == 0)
              {
                node.n_plate = n;
                node.m       = m;
                const double tp = t_of(joint.plate[0]), op = o_of(joint.plate[0]);
                node.face[0]    = (-0.5 - op) * tp;
                node.face[1]    = (0.5 - op) * tp;
                const Tensor<1, 3> n_web = shell_normal(vertices, corners[joint.web]);
                const double       c     = n_web * m > 0 ? 1 : -1;
                const double       tw = t_of(joint.web), ow = o_of(joint.web);
                const double       lower = (-0.5 - ow) * tw * c, upper = (0.5 - ow) * tw * c;
                node.width[0]       = std::min(lower, upper);
                node.width[1]       = std::max(lower, upper);
                node.web_lower_side = c > 0 ? 0 : 1;
                node.web_face       = (centroid(vertices, corners[joint.web]) - vertices[v]) * n > 0 ? 1 : 0;
              }
            else if (std::abs(std::abs(m * node.m) - 1) > 1e-9 || std::abs(n * node.n_plate - 1) > 1e-9)
              throw MeshFileError("mesh file '" + file + "': the joint line bends, or two joints meet, at shell " +
                                  number(*this, joint.web) + ": only straight T-joints that do not meet are extruded");
            node.plate_shells.insert(joint.plate, joint.plate + 2);
            node.web_shells.insert(joint.web);
          }
      std::vector<std::vector<unsigned int>> node_shells(vertices.size());
      for (unsigned int s = 0; s < shells.size(); ++s)
        for (const unsigned int v : corners[s])
          node_shells[v].push_back(s);
      for (const auto &[v, node] : joint_nodes)
        for (const unsigned int s : node_shells[v])
          if (!node.plate_shells.count(s) && !node.web_shells.count(s))
            throw MeshFileError("mesh file '" + file + "': a T-joint line ends inside a plate, or meets another "
                                "plate, at shell " + number(*this, s) +
                                ": joint lines must run to the plate's free edges");

      // Plain nodes: the mean of their shells' normals, thicknesses, offsets.
      const std::size_t         n = vertices.size();
      std::vector<Tensor<1, 3>> normal(n);
      std::vector<double>       thickness(n, 0), offset(n, 0), stretch(n, 1);
      for (std::size_t v = 0; v < n; ++v)
        if (!joint_nodes.count(v) && !node_shells[v].empty())
          {
            for (const unsigned int s : node_shells[v])
              {
                normal[v] += shell_normal(vertices, corners[s]);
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
                const double c = normal[v] * shell_normal(vertices, corners[s]);
                if (c < 0.5)
                  throw MeshFileError("mesh file '" + file + "': the shells at shell " + number(*this, s) +
                                      " fold by more than 120 degrees: too sharp a fold for one normal per node");
                stretch[v] = std::max(stretch[v], 1 / c);
              }
          }

      ImportedMesh mesh;
      mesh.file       = file;
      mesh.part_names = part_names;
      // Vertices: two per plain node (lower, upper), four per joint node
      // (side minus lower, minus upper, plus lower, plus upper).
      std::vector<unsigned int> base(n);
      for (std::size_t v = 0; v < n; ++v)
        {
          base[v]         = mesh.vertices.size();
          const auto node = joint_nodes.find(v);
          if (node == joint_nodes.end())
            {
              const Tensor<1, 3> d = normal[v] * (stretch[v] * thickness[v]);
              mesh.vertices.push_back(vertices[v] + d * (-0.5 - offset[v]));
              mesh.vertices.push_back(vertices[v] + d * (0.5 - offset[v]));
            }
          else
            for (unsigned int side = 0; side < 2; ++side)
              for (unsigned int face = 0; face < 2; ++face)
                mesh.vertices.push_back(vertices[v] + node->second.width[side] * node->second.m +
                                        node->second.face[face] * node->second.n_plate);
        }
      // The lower and upper vertex of shell s at its corner v.
      const auto ends = [&](const unsigned int s, const unsigned int v) -> std::pair<unsigned int, unsigned int> {
        const auto node = joint_nodes.find(v);
        if (node == joint_nodes.end())
          return {base[v], base[v] + 1};
        const JointNode &j = node->second;
        if (j.plate_shells.count(s))
          {
            const unsigned int side = (centroid(vertices, corners[s]) - vertices[v]) * j.m > 0 ? 1 : 0;
            return {base[v] + 2 * side, base[v] + 2 * side + 1};
          }
        return {base[v] + 2 * j.web_lower_side + j.web_face, base[v] + 2 * (1 - j.web_lower_side) + j.web_face};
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
      // The strip of plate under each joint edge, in the plate's part.
      for (const JointEdge &joint : joints)
        {
          const JointNode &ja = joint_nodes.at(joint.a), &jb = joint_nodes.at(joint.b);
          unsigned int     a = joint.a, b = joint.b;
          // Right-handed: (b - a) x m along the plate's normal.
          if (cross_product_3d(vertices[b] - vertices[a], ja.m) * ja.n_plate < 0)
            std::swap(a, b);
          const bool         flip_b = jb.m * ja.m < 0;
          ImportedMesh::Cell cell;
          for (unsigned int face = 0; face < 2; ++face)
            for (unsigned int side = 0; side < 2; ++side)
              {
                cell.vertices[4 * face + 2 * side]     = base[a] + 2 * side + face;
                cell.vertices[4 * face + 2 * side + 1] = base[b] + 2 * (flip_b ? 1 - side : side) + face;
              }
          cell.part        = shells[joint.plate[0]].part;
          cell.file_number = shells[joint.plate[0]].file_number;
          mesh.cells.push_back(cell);
          for (unsigned int face = 0; face < 2; ++face)
            {
              ImportedMesh::BoundaryFace f;
              f.vertices = {cell.vertices[4 * face], cell.vertices[4 * face + 1], cell.vertices[4 * face + 3],
                            cell.vertices[4 * face + 2]};
              f.id       = face == 0 ? lower_id : upper_id;
              mesh.boundary_faces.push_back(f);
            }
        }
      // Tagged edges: the faces through the thickness of the shells at them,
      // and the end of a strip where a joint line meets a tagged edge.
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
          for (const unsigned int v : edge.vertices)
            if (joint_nodes.count(v))
              mesh.boundary_faces.push_back({{base[v], base[v] + 1, base[v] + 3, base[v] + 2}, edge.id});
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
        text << (p ? ", " : " ") << part_names[p] << " (" << count[p] << ", t = " << part_thickness[p] * 1e3
             << " mm" << (part_offset[p] != 0 ? ", offset " + std::to_string(part_offset[p]) : "") << ")";
      return text.str();
    }
  } // namespace Geometry
} // namespace IceImpact
