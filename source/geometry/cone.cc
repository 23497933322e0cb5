#include <ice_impact/geometry/shape.h>
#include <ice_impact/geometry/star_shaped_mesh.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * The conic iceberg of paper §3.3 (Fig. 10), striking apex-first: a
     * right circular cone of base radius R and apex angle α (full angle),
     * height H = R / tan(α/2), its flat base (the back face, boundary id 1,
     * held and driven) on the plane z = z_c and its apex at center - H e_z.
     * The paper gives no size; the default base diameter 3 m and α = 90°
     * keep the cone in the 3 m envelope of its prism and cube
     * (doc/validation_fpso.md). Meshed star-shaped about the base centre
     * (star_shaped_mesh.h): along a unit direction d with axial part d_s =
     * -d_z ≥ 0 and radial part d_r, the lateral surface lies at
     * R / (d_r + d_s R/H); the apex and the base rim are mesh vertices and
     * lines. Boundary ids: 0 the lateral surface, 1 the base.
     */
    class Cone : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Base radius", "1.5", dealii::Patterns::Double(),
                          "Radius R of the flat base (the back face) [m].");
        prm.declare_entry("Apex angle", "90", dealii::Patterns::Double(),
                          "Full opening angle α at the apex [degrees], 0 < α < 180; "
                          "the height is R / tan(α/2).");
        prm.declare_entry("Element size", "0.05", dealii::Patterns::Double(),
                          "Target edge length of the surface elements [m].");
        prm.declare_entry("Center", "0, 0, 0",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Centre of the base [m]; the apex is at center - (0, 0, H).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        radius                 = prm.get_double("Base radius");
        const double angle_deg = prm.get_double("Apex angle");
        h                      = prm.get_double("Element size");
        require(radius > 0, "Base radius", "must be positive");
        require(angle_deg > 0 && angle_deg < 180, "Apex angle", "must lie strictly between 0 and 180 degrees");
        require(h > 0, "Element size", "must be positive");
        height = radius / std::tan(angle_deg * M_PI / 360.);
        require(h <= std::min(radius, height), "Element size",
                "must not exceed the base radius or the height of the cone");
        const auto c = parse_number_list(prm.get("Center"), "Center");
        center       = dealii::Point<3>(c[0], c[1], c[2]);
      }

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        const double R = radius, H = height;
        const auto   distance = [R, H](const dealii::Tensor<1, 3> &d) {
          const double radial = std::hypot(d[0], d[1]);
          return R / (radial + std::max(0., -d[2]) * R / H);
        };
        // The nearest point of the lateral surface: R H / sqrt(R² + H²).
        create_star_shaped_mesh(tria, center, distance, R * H / std::hypot(R, H), std::max(R, H),
                                h, true);
      }

      std::set<dealii::types::boundary_id>
      default_held_boundary_ids() const override
      {
        return {1};
      }

    private:
      double           radius = 1.5;
      double           height = 1.5;
      double           h      = 0.05;
      dealii::Point<3> center;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::Cone,
                          "cone",
                          "cone striking apex-first (apex towards -z), flat base at the "
                          "centre; boundary ids 0 = lateral surface, 1 = base (back face)")
