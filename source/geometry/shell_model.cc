#include <ice_impact/geometry/shell_model.h>

#include <cmath>
#include <deque>
#include <map>
#include <sstream>

namespace IceImpact
{
  namespace Geometry
  {
    using namespace dealii;

    namespace
    {
      /** The unit normal of a shell: its diagonals' cross product (counter-clockwise corners). */
      Tensor<1, 3>
      shell_normal(const std::vector<Point<3>> &x, const std::array<unsigned int, 4> &v)
      {
        const Tensor<1, 3> n = cross_product_3d(x[v[2]] - x[v[0]], x[v[3]] - x[v[1]]);
        return n / n.norm();
      }

      /**
       * Orient connected shells alike: across every edge two neighbours run
       * in opposite directions. Each piece keeps the orientation of its
       * first shell (in the file's order).
       */
      std::vector<std::array<unsigned int, 4>>
      oriented(const ShellModel &model)
      {
        const std::string file = model.file;
        std::map<std::pair<unsigned int, unsigned int>, std::vector<unsigned int>> edge_shells;
        for (unsigned int s = 0; s < model.shells.size(); ++s)
          for (unsigned int i = 0; i < 4; ++i)
            {
              const unsigned int a = model.shells[s].vertices[i], b = model.shells[s].vertices[(i + 1) % 4];
              auto &list = edge_shells[{std::min(a, b), std::max(a, b)}];
              list.push_back(s);
              if (list.size() == 3)
                throw MeshFileError(
                  "mesh file '" + file + "': the edge between shells " +
                  std::to_string(model.shells[list[0]].file_number) + ", " +
                  std::to_string(model.shells[list[1]].file_number) + " and " +
                  std::to_string(model.shells[s].file_number) +
                  " joins three or more plates (a T- or cross-joint): shell models with joints "
                  "are not extruded yet; mesh the structure as hexahedra ('mesh file') or use "
                  "the generated 'fpso side segment'");
            }
        std::vector<std::array<unsigned int, 4>> corners(model.shells.size());
        std::vector<int>                         state(model.shells.size(), 0); // 0 unseen, 1 kept, -1 flipped
        const auto runs = [&](const unsigned int s, const unsigned int a, const unsigned int b) {
          for (unsigned int i = 0; i < 4; ++i)
            if (corners[s][i] == a && corners[s][(i + 1) % 4] == b)
              return true;
          return false;
        };
        for (unsigned int first = 0; first < model.shells.size(); ++first)
          {
            if (state[first] != 0)
              continue;
            state[first]   = 1;
            corners[first] = model.shells[first].vertices;
            std::deque<unsigned int> queue{first};
            while (!queue.empty())
              {
                const unsigned int s = queue.front();
                queue.pop_front();
                for (unsigned int i = 0; i < 4; ++i)
                  {
                    const unsigned int a = corners[s][i], b = corners[s][(i + 1) % 4];
                    for (const unsigned int t : edge_shells[{std::min(a, b), std::max(a, b)}])
                      {
                        if (t == s)
                          continue;
                        if (state[t] == 0)
                          {
                            const auto &v = model.shells[t].vertices;
                            corners[t]    = v;
                            state[t]      = 1;
                            if (runs(t, a, b))
                              {
                                corners[t] = {v[0], v[3], v[2], v[1]};
                                state[t]   = -1;
                              }
                            queue.push_back(t);
                          }
                        else if (runs(t, a, b))
                          throw MeshFileError("mesh file '" + file + "': the shells around shell " +
                                              std::to_string(model.shells[t].file_number) +
                                              " cannot be oriented alike (a one-sided surface)");
                      }
                  }
              }
          }
        return corners;
      }
    } // namespace


    ImportedMesh
    ShellModel::extrude(const types::boundary_id upper_id, const types::boundary_id lower_id) const
    {
      for (std::size_t p = 0; p < part_names.size(); ++p)
        if (!(part_thickness[p] > 0))
          throw MeshFileError("mesh file '" + file + "': the part '" + part_names[p] +
                              "' has no thickness (give it in 'Thicknesses')");
      const auto corners = oriented(*this);

      // Per node: the sum of its shells' normals, thicknesses and offsets.
      const std::size_t         n = vertices.size();
      std::vector<Tensor<1, 3>> normal(n);
      std::vector<double>       thickness(n, 0), offset(n, 0);
      std::vector<unsigned int> count(n, 0);
      for (std::size_t s = 0; s < shells.size(); ++s)
        {
          const Tensor<1, 3> ns = shell_normal(vertices, corners[s]);
          for (const unsigned int v : corners[s])
            {
              normal[v] += ns;
              thickness[v] += part_thickness[shells[s].part];
              offset[v] += part_offset[shells[s].part];
              ++count[v];
            }
        }
      // The thickness across a fold: the node moves along the mean normal
      // by 1 / cos(θ/2) of it, θ the fold's angle, so that each shell's
      // plate keeps its thickness normal to itself.
      std::vector<double> stretch(n, 1);
      for (std::size_t v = 0; v < n; ++v)
        if (count[v] > 0)
          {
            normal[v] /= normal[v].norm();
            thickness[v] /= count[v];
            offset[v] /= count[v];
          }
      for (std::size_t s = 0; s < shells.size(); ++s)
        {
          const Tensor<1, 3> ns = shell_normal(vertices, corners[s]);
          for (const unsigned int v : corners[s])
            {
              const double c = normal[v] * ns;
              if (c < 0.5)
                throw MeshFileError("mesh file '" + file + "': the shells at shell " +
                                    std::to_string(shells[s].file_number) +
                                    " fold by more than 120 degrees: too sharp a fold for one "
                                    "normal per node");
              stretch[v] = std::max(stretch[v], 1 / c);
            }
        }

      ImportedMesh mesh;
      mesh.file       = file;
      mesh.part_names = part_names;
      // Node v's lower copy is 2 v, its upper copy 2 v + 1.
      mesh.vertices.resize(2 * n);
      for (std::size_t v = 0; v < n; ++v)
        {
          const Tensor<1, 3> d = normal[v] * (stretch[v] * thickness[v]);
          mesh.vertices[2 * v]     = vertices[v] + d * (-0.5 - offset[v]);
          mesh.vertices[2 * v + 1] = vertices[v] + d * (0.5 - offset[v]);
        }
      // Corners counter-clockwise at the bottom, then the top: to deal.II's
      // lexicographic order.
      static constexpr unsigned int lexicographic[4] = {0, 1, 3, 2};
      for (std::size_t s = 0; s < shells.size(); ++s)
        {
          ImportedMesh::Cell cell;
          for (unsigned int i = 0; i < 4; ++i)
            {
              cell.vertices[i]     = 2 * corners[s][lexicographic[i]];
              cell.vertices[i + 4] = 2 * corners[s][lexicographic[i]] + 1;
            }
          cell.part        = shells[s].part;
          cell.file_number = shells[s].file_number;
          mesh.cells.push_back(cell);
          ImportedMesh::BoundaryFace lower, upper;
          for (unsigned int i = 0; i < 4; ++i)
            {
              lower.vertices[i] = 2 * corners[s][i];
              upper.vertices[i] = 2 * corners[s][i] + 1;
            }
          lower.id = lower_id;
          upper.id = upper_id;
          mesh.boundary_faces.push_back(lower);
          mesh.boundary_faces.push_back(upper);
        }
      for (const Edge &edge : edges)
        {
          const unsigned int         a = edge.vertices[0], b = edge.vertices[1];
          ImportedMesh::BoundaryFace side;
          side.vertices = {2 * a, 2 * b, 2 * b + 1, 2 * a + 1};
          side.id       = edge.id;
          mesh.boundary_faces.push_back(side);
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
