#include <cmath>
#include <map>

#include "vtk_cells.h"

namespace IceImpact
{
  namespace Geometry
  {
    namespace
    {
      [[noreturn]] void
      fail(const std::string &file, const std::string &message)
      {
        throw MeshFileError("mesh file '" + file + "': " + message);
      }
    } // namespace


    VtkCells::VtkCells(ImportedMesh &mesh, const std::string &part_array)
      : mesh(mesh)
      , part_array(part_array)
    {}


    void
    VtkCells::add(const std::vector<double> &connectivity, const std::vector<double> &offsets,
                  const std::vector<double> &types, const std::vector<double> &values,
                  const unsigned int first_vertex)
    {
      const std::string &file = mesh.file;
      if (offsets.size() != types.size())
        fail(file, "the numbers of cells and of cell types differ");
      if (!values.empty())
        {
          has_parts = true;
          if (values.size() != types.size())
            fail(file, "the cell-data array '" + part_array + "' does not hold one value per cell");
        }
      for (const double v : connectivity)
        if (v < 0 || first_vertex + v >= mesh.vertices.size())
          fail(file, "the connectivity names a point the file does not hold");

      // VTK numbers a hexahedron's and a quadrilateral's corners around the
      // bottom face, then the top; deal.II's order is lexicographic.
      static constexpr unsigned int hex_order[8]  = {0, 1, 3, 2, 4, 5, 7, 6};
      static constexpr unsigned int quad_order[4] = {0, 1, 3, 2};
      std::size_t                   begin         = 0;
      for (std::size_t k = 0; k < types.size(); ++k, ++cell_number)
        {
          const int         type = static_cast<int>(types[k]);
          const std::size_t end  = static_cast<std::size_t>(offsets[k]);
          if (end > connectivity.size() || end < begin)
            fail(file, "the offsets of the cells do not fit the connectivity");
          const long value = values.empty() ? 0 : std::lround(values[k]);
          if (type == 12 && end - begin == 8)
            {
              ImportedMesh::Cell cell;
              for (unsigned int i = 0; i < 8; ++i)
                cell.vertices[i] = first_vertex + static_cast<unsigned int>(connectivity[begin + hex_order[i]]);
              cell.file_number = cell_number;
              cells.push_back({cell, value});
            }
          else if (type == 9 && end - begin == 4)
            {
              if (value < 0 || value > 254)
                fail(file, "quadrilateral " + std::to_string(cell_number) + " has the boundary id " +
                             std::to_string(value) + " in '" + part_array + "', outside 0-254");
              ImportedMesh::BoundaryFace face;
              for (unsigned int i = 0; i < 4; ++i)
                face.vertices[i] = first_vertex + static_cast<unsigned int>(connectivity[begin + quad_order[i]]);
              face.id = value;
              mesh.boundary_faces.push_back(face);
              surface_ids.insert(value);
            }
          else if (type != 1 && type != 3)
            {
              static const std::map<int, std::string> names = {
                {5, "triangle"},     {10, "tetrahedron"},
                {13, "wedge"},       {14, "pyramid"},
                {23, "quadratic quadrilateral"}, {24, "quadratic tetrahedron"},
                {25, "quadratic hexahedron"},    {29, "triquadratic hexahedron"}};
              const auto name = names.find(type);
              fail(file, "cell " + std::to_string(cell_number) + " is a " +
                           (name == names.end() ? "cell" : name->second) + " (VTK type " + std::to_string(type) +
                           "): a mesh file must hold 8-node hexahedra (and quadrilaterals for its "
                           "boundary) only");
            }
          begin = end;
        }
    }


    void
    VtkCells::finish()
    {
      std::map<long, unsigned int> part_of;
      if (has_parts)
        {
          mesh.part_names.clear();
          std::set<long> values;
          for (const auto &cell : cells)
            values.insert(cell.second);
          for (const long v : values)
            {
              part_of[v] = mesh.part_names.size();
              mesh.part_names.push_back(part_array + " " + std::to_string(v));
            }
        }
      for (auto &[cell, value] : cells)
        {
          cell.part = has_parts ? part_of[value] : 0;
          mesh.cells.push_back(cell);
        }
      for (const long id : surface_ids)
        mesh.boundary_names.push_back(std::to_string(id));
    }
  } // namespace Geometry
} // namespace IceImpact
