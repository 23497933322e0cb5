// An iceberg shape as a plugin: a half ellipsoid
// (cookbooks/ellipsoidal_iceberg/doc.md). Built as a shared library of its
// own and loaded by 'Additional shared libraries'; no file of IceImpact
// changes.
#include <ice_impact/geometry/shape.h>
#include <ice_impact/geometry/star_shaped_mesh.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
#include <cmath>

namespace EllipsoidalIceberg
{
  using namespace IceImpact;

  /**
   * Half of the ellipsoid (x/a)² + (y/b)² + (z/c)² ≤ 1 about its centre,
   * cut by the plane z = z_centre (the flat back face, boundary id 1, held
   * by default), its pole at centre - (0, 0, c). A ray from the centre in
   * the unit direction d leaves it at 1 / sqrt((d_x/a)² + (d_y/b)² +
   * (d_z/c)²), so the cubed-sphere mesh of the library's star-shaped
   * bodies (ice_impact/geometry/star_shaped_mesh.h) meshes it.
   */
  class HalfEllipsoid : public Geometry::Shape
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Semi-axes", "1.5, 1, 0.8",
                        dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                        "Semi-axes a, b, c along x, y, z [m]; the pole is at centre - (0, 0, c).");
      prm.declare_entry("Element size", "0.1", dealii::Patterns::Double(),
                        "Target edge length of the surface elements [m].");
      prm.declare_entry("Center", "0, 0, 0",
                        dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                        "Centre of the ellipsoid = centre of the flat back face [m].");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      const auto axes = parse_number_list(prm.get("Semi-axes"), "Semi-axes");
      std::copy(axes.begin(), axes.end(), semi_axes);
      h = get_number(prm, "Element size");
      require(*std::min_element(semi_axes, semi_axes + 3) > 0, "Semi-axes", "must be positive");
      require(h > 0 && h <= smallest(), "Element size",
              "must be positive and not exceed the smallest semi-axis");
      const auto c = parse_number_list(prm.get("Center"), "Center");
      center       = dealii::Point<3>(c[0], c[1], c[2]);
    }

    ElementEstimate
    estimate_elements() const override
    {
      return {Geometry::count_star_shaped_elements(smallest(), largest(), h, true), "Element size"};
    }

    void
    create_mesh(dealii::Triangulation<3> &tria) const override
    {
      const double a = semi_axes[0], b = semi_axes[1], c = semi_axes[2];
      const auto   distance = [a, b, c](const dealii::Tensor<1, 3> &d) {
        return 1. / std::sqrt(d[0] * d[0] / (a * a) + d[1] * d[1] / (b * b) + d[2] * d[2] / (c * c));
      };
      Geometry::create_star_shaped_mesh(tria, center, distance, smallest(), largest(), h, true);
    }

    std::set<dealii::types::boundary_id>
    default_held_boundary_ids() const override
    {
      return {1};
    }

  private:
    double
    smallest() const
    {
      return *std::min_element(semi_axes, semi_axes + 3);
    }
    double
    largest() const
    {
      return *std::max_element(semi_axes, semi_axes + 3);
    }

    double           semi_axes[3] = {1.5, 1, 0.8};
    double           h            = 0.1;
    dealii::Point<3> center;
  };
} // namespace EllipsoidalIceberg

ICE_IMPACT_REGISTER_SHAPE(EllipsoidalIceberg::HalfEllipsoid,
                          "half ellipsoid",
                          "half of an ellipsoid with semi-axes a, b, c, pole towards -z, flat "
                          "back face at the centre; a plugin of cookbooks/ellipsoidal_iceberg; "
                          "boundary ids 0 = surface, 1 = back face")
