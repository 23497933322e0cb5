#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria.h>

#include <functional>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * Hexahedral "cubed-sphere" mesh of a body that is star-shaped about a
     * centre: every ray from the centre in direction d (|d| = 1) leaves the
     * body once, at distance surface_distance(d). An inner cube of
     * half-width 0.4 L (L the smallest surface distance) is joined to the
     * surface by six shells, each the image of a cube face on an
     * equiangular grid, blended linearly from the cube face to the surface
     * in radial layers; no cell has more than one face on the surface and
     * none is degenerate. The cube edge has n = 2 round(π L̄ / 4h) cells (L̄
     * the mean of the smallest and largest surface distance), the shells
     * round((L_max - 0.4 L) / h) layers.
     *
     * With @p half, only the half-space z ≤ z_center is meshed: the plane
     * z = z_center is a grid plane and becomes the flat back face
     * (boundary id 1), and the body's front (its pole, apex, ...) points
     * in -z. Otherwise the whole body is meshed. Other boundary faces get
     * id 0.
     *
     * @p largest_distance bounds surface_distance() from above (for the
     * layer count). Used by the sphere (paper §3.1) and the cone shapes.
     */
    void
    create_star_shaped_mesh(dealii::Triangulation<3> &                           tria,
                            const dealii::Point<3> &                             center,
                            const std::function<double(const dealii::Tensor<1, 3> &)> &surface_distance,
                            const double                                         smallest_distance,
                            const double                                         largest_distance,
                            const double                                         element_size,
                            const bool                                           half);
  } // namespace Geometry
} // namespace IceImpact
