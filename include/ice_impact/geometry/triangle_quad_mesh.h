#pragma once

#include <deal.II/base/point.h>

#include <array>
#include <vector>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * A mesh of quadrilaterals in a plane: points (two coordinates) and
     * cells (four point indices, counterclockwise). The cross-section that
     * a prismatic shape extrudes.
     */
    struct QuadMesh2
    {
      std::vector<dealii::Point<2>>            points;
      std::vector<std::array<unsigned int, 4>> cells;
    };

    /**
     * An equilateral triangle @p corners (counterclockwise) meshed in rings
     * parallel to its sides, 2 round(s / 2h) cells along every side as
     * the prism's three-quadrilateral mesh, but without its small cells
     * near the centroid: the rings lose cells towards the centre through their corners
     * and through one five-sided vertex pair per side where needed, and the
     * interior points are then placed to make the smallest cell as large as
     * possible (doc/running.md, "Shapes": "The prism's cross-section in
     * rings"). Throws std::invalid_argument for fewer than 8 cells along a
     * side.
     */
    QuadMesh2
    triangle_ring_mesh(const std::array<dealii::Point<2>, 3> &corners, const double h);

    /**
     * The smallest cell length area / longest edge over the cells of @p mesh:
     * for a prism extruded in layers at least this thick, the length l = V /
     * largest face area that sets the stable time step (doc/formulation.md).
     */
    double
    shortest_cell_length(const QuadMesh2 &mesh);
  } // namespace Geometry
} // namespace IceImpact
