#pragma once

#include <deal.II/base/point.h>
#include <deal.II/grid/tria_description.h>

#include <array>
#include <vector>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * Append the hexahedron with the given vertices (deal.II's lexicographic
     * order: vertex c at offsets (c & 1, (c >> 1) & 1, (c >> 2) & 1) of the
     * local i, j, k grid) to @p cells, mirrored in the first direction if
     * needed so that its Jacobian is positive. For the structured meshes the
     * shapes build vertex by vertex.
     */
    inline void
    add_oriented_hexahedron(const std::vector<dealii::Point<3>> &vertices,
                            std::array<unsigned int, 8>          ids,
                            std::vector<dealii::CellData<3>> &   cells)
    {
      const dealii::Tensor<1, 3> ex = vertices[ids[1]] - vertices[ids[0]];
      const dealii::Tensor<1, 3> ey = vertices[ids[2]] - vertices[ids[0]];
      const dealii::Tensor<1, 3> ez = vertices[ids[4]] - vertices[ids[0]];
      if (dealii::cross_product_3d(ex, ey) * ez < 0)
        for (unsigned int c = 0; c < 8; c += 2)
          std::swap(ids[c], ids[c + 1]);
      dealii::CellData<3> cell;
      for (unsigned int c = 0; c < 8; ++c)
        cell.vertices[c] = ids[c];
      cells.push_back(cell);
    }
  } // namespace Geometry
} // namespace IceImpact
