#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/imported_mesh.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace IceImpact
{
  namespace Geometry
  {
    using namespace dealii;

    namespace
    {
      /**
       * Sign of the Jacobian at each corner of a hexahedron with vertices in
       * deal.II's order (vertex i at (i & 1, i >> 1 & 1, i >> 2 & 1) of the
       * unit cube): the triple product of the three edges leaving the
       * corner, each taken in the direction of its reference axis. +1 at
       * every corner for a cell of positive volume in deal.II's numbering.
       */
      int
      orientation(const std::vector<Point<3>> &x, const std::array<unsigned int, 8> &v)
      {
        int positive = 0, negative = 0;
        for (unsigned int corner = 0; corner < 8; ++corner)
          {
            Tensor<1, 3> edge[3];
            for (unsigned int d = 0; d < 3; ++d)
              {
                const unsigned int other = corner ^ (1u << d);
                edge[d] = (corner & (1u << d)) ? x[v[corner]] - x[v[other]] : x[v[other]] - x[v[corner]];
              }
            const double det = edge[0] * cross_product_3d(edge[1], edge[2]);
            positive += det > 0;
            negative += det < 0;
          }
        return positive == 8 ? 1 : negative == 8 ? -1 : 0;
      }


      /**
       * Whether the cells of @p mesh are numbered the other way round
       * throughout (then they are mirrored): a convention. Single inverted
       * or tangled cells are a broken mesh that a silent fix would hide
       * (their volume, mass and stable step are wrong), and are refused.
       */
      bool
      numbered_mirrored(const ImportedMesh &mesh)
      {
        unsigned long             n_negative = 0;
        const ImportedMesh::Cell *first_negative = nullptr, *first_positive = nullptr;
        for (const ImportedMesh::Cell &cell : mesh.cells)
          {
            const int sign = orientation(mesh.vertices, cell.vertices);
            if (sign == 0)
              throw MeshFileError("mesh file '" + mesh.file + "': cell " + std::to_string(cell.file_number) +
                                  " is tangled (the sign of its Jacobian changes between its "
                                  "corners) or has zero volume");
            if (sign < 0)
              {
                ++n_negative;
                if (!first_negative)
                  first_negative = &cell;
              }
            else if (!first_positive)
              first_positive = &cell;
          }
        const bool mirror = n_negative == mesh.cells.size();
        if (n_negative > 0 && !mirror)
          throw MeshFileError("mesh file '" + mesh.file + "': " + std::to_string(n_negative) + " of " +
                              std::to_string(mesh.cells.size()) +
                              " cells are inverted (numbered against the others, negative volume), "
                              "the first is cell " + std::to_string(first_negative->file_number) +
                              " (cell " + std::to_string(first_positive->file_number) +
                              " is the right way round)");
        return mirror;
      }


      /** deal.II's create_triangulation(), its refusal an error naming the file. */
      void
      create_checked(Triangulation<3> &tria, const std::string &file, const std::vector<Point<3>> &vertices,
                     std::vector<CellData<3>> &cells)
      {
        GridTools::consistently_order_cells(cells);
        try
          {
            tria.create_triangulation(vertices, cells, SubCellData());
          }
        catch (const ExceptionBase &error)
          {
            std::ostringstream reason;
            error.print_info(reason);
            std::string text = reason.str();
            text.erase(0, text.find_first_not_of(" \t\n"));
            text.erase(text.find_last_not_of(" \t\n") + 1);
            throw MeshFileError("mesh file '" + file + "' does not make a valid mesh: " + text);
          }
      }


      /**
       * The ids of @p faces on the boundary of @p tria, whose vertex i is
       * the file's vertex v with new_index[v] = i; 0 on the other faces.
       */
      void
      set_boundary_ids(Triangulation<3> &tria, const std::vector<ImportedMesh::BoundaryFace> &faces,
                       const std::vector<unsigned int> &new_index)
      {
        std::map<std::array<unsigned int, 4>, types::boundary_id> face_ids;
        for (const ImportedMesh::BoundaryFace &face : faces)
          {
            std::array<unsigned int, 4> key;
            bool                        in_mesh = true;
            for (unsigned int i = 0; i < 4; ++i)
              {
                key[i]  = new_index[face.vertices[i]];
                in_mesh = in_mesh && key[i] != numbers::invalid_unsigned_int;
              }
            std::sort(key.begin(), key.end());
            if (in_mesh)
              face_ids[key] = face.id;
          }
        for (const auto &cell : tria.active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                std::array<unsigned int, 4> key;
                for (unsigned int i = 0; i < 4; ++i)
                  key[i] = cell->face(f)->vertex_index(i);
                std::sort(key.begin(), key.end());
                const auto id = face_ids.find(key);
                cell->face(f)->set_boundary_id(id == face_ids.end() ? 0 : id->second);
              }
      }
    } // namespace


    void
    ImportedMesh::create_triangulation(Triangulation<3> &tria) const
    {
      if (cells.empty())
        throw MeshFileError("mesh file '" + file + "' holds no hexahedra");
      const bool mirror = numbered_mirrored(*this);

      // Only the vertices of cells enter the triangulation; the map renumbers
      // the boundary faces' vertices with them.
      std::vector<unsigned int> new_index(vertices.size(), numbers::invalid_unsigned_int);
      std::vector<Point<3>>     used;
      std::vector<CellData<3>>  cell_data(cells.size());
      for (std::size_t c = 0; c < cells.size(); ++c)
        {
          cell_data[c].vertices.resize(8);
          for (unsigned int i = 0; i < 8; ++i)
            {
              // Mirrored through the reference mid-plane z = 1/2.
              const unsigned int v = cells[c].vertices[mirror ? i ^ 4u : i];
              if (new_index[v] == numbers::invalid_unsigned_int)
                {
                  new_index[v] = used.size();
                  used.push_back(vertices[v]);
                }
              cell_data[c].vertices[i] = new_index[v];
            }
          cell_data[c].material_id = cells[c].part;
          cell_data[c].manifold_id = numbers::flat_manifold_id;
        }
      create_checked(tria, file, used, cell_data);
      set_boundary_ids(tria, boundary_faces, new_index);
    }


    std::string
    ImportedMesh::summary() const
    {
      std::vector<unsigned long> count(part_names.size(), 0);
      for (const Cell &cell : cells)
        ++count[cell.part];
      std::ostringstream text;
      text << "mesh file '" << file << "': " << cells.size() << " hexahedra";
      if (part_names.size() > 1 || part_names[0] != "all")
        {
          text << ", components";
          for (std::size_t p = 0; p < part_names.size(); ++p)
            text << (p ? ", " : " ") << part_names[p] << " (" << count[p] << ")";
        }
      if (!boundary_names.empty())
        {
          text << ", boundary ids";
          for (std::size_t b = 0; b < boundary_names.size(); ++b)
            text << (b ? ", " : " ") << boundary_names[b];
        }
      return text.str();
    }
  } // namespace Geometry
} // namespace IceImpact
