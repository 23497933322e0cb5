#include <ice_impact/geometry/shape.h>
#include <ice_impact/geometry/star_shaped_mesh.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * The spherical iceberg of paper §3.1: a sphere of given radius
     * truncated by a flat back face through its centre (a hemisphere), the
     * pole pointing in -z; or, with 'Portion = full sphere', the whole
     * sphere (to be held at its far pole instead of its back face). Meshed
     * as a "cubed sphere" (star_shaped_mesh.h): an inner cube of half-width
     * 0.4 R and shells that join each cube face to the matching cap of the
     * sphere, n = 2 round(π R / 4h) cells along a cube edge, giving surface
     * cells of about the element size h, and round(0.6 R / h) radial
     * layers. The back face is exactly flat.
     * Boundary ids: 0 the spherical surface, 1 the flat back face (held).
     */
    class Sphere : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Radius", "1", dealii::Patterns::Double(),
                          "Sphere radius R [m] (paper §3.1: 1 m).");
        prm.declare_entry("Element size", "0.05", dealii::Patterns::Double(),
                          "Target edge length of the surface elements [m] (paper §3.1: "
                          "50 mm, after the convergence study of Gao et al. 2015); the "
                          "inner core is meshed about twice as finely.");
        prm.declare_entry("Center", "0, 0, 0",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Centre of the sphere = centre of the flat back face [m]; "
                          "the pole is at center - (0, 0, R).");
        prm.declare_entry("Portion", "hemisphere", dealii::Patterns::Selection("hemisphere|full sphere"),
                          "'hemisphere': the paper's body, truncated by a flat back face "
                          "(boundary id 1) through the centre; 'full sphere': the whole "
                          "sphere, all of its surface id 0 (hold it e.g. at its far pole).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        radius = prm.get_double("Radius");
        h      = prm.get_double("Element size");
        require(radius > 0, "Radius", "must be positive");
        require(h > 0, "Element size", "must be positive");
        require(h <= radius, "Element size", "must not exceed the radius");
        const auto c = parse_number_list(prm.get("Center"), "Center");
        center       = dealii::Point<3>(c[0], c[1], c[2]);
        full         = prm.get("Portion") == "full sphere";
      }

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        const double r = radius;
        create_star_shaped_mesh(
          tria, center, [r](const dealii::Tensor<1, 3> &) { return r; }, radius, radius, h, !full);
      }

      std::set<dealii::types::boundary_id>
      default_held_boundary_ids() const override
      {
        if (full)
          return {};
        return {1};
      }

    private:
      double           radius = 1;
      double           h      = 0.05;
      dealii::Point<3> center;
      bool             full = false;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::Sphere,
                          "sphere",
                          "hemisphere (sphere truncated by a flat back face through its "
                          "centre, pole towards -z) or full sphere; boundary ids 0 = "
                          "surface, 1 = back face")
