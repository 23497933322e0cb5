#include <ice_impact/material_point/load_path.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace MaterialPoint
  {
    /**
     * Shear strain ε_xy prescribed, all other stresses zero: a pure shear
     * stress state (p = 0), which for Tsai-Wu yields at J2 = a0. Plastic
     * flow is dilatant there (∂f/∂p ≠ 0), which the free normal strains
     * take up.
     */
    class PureShear : public LoadPath
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Shear strain", "0.005", dealii::Patterns::Double(),
                          "Final tensor shear strain eps_xy (= gamma_xy / 2).");
        prm.declare_entry("Number of steps", "200", dealii::Patterns::Integer(1));
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        strain  = get_number(prm, "Shear strain");
        n_steps = prm.get_integer("Number of steps");
        require(strain != 0., "Shear strain", "must not be zero");
      }
      std::vector<PathSegment>
      segments() const override
      {
        PathSegment s{};
        s.control.fill(Control::stress);
        s.control[5]   = Control::strain;
        s.increment[5] = strain;
        s.n_steps      = n_steps;
        return {s};
      }

    private:
      double       strain  = 0.005;
      unsigned int n_steps = 200;
    };
  } // namespace MaterialPoint
} // namespace IceImpact

ICE_IMPACT_REGISTER_LOAD_PATH(IceImpact::MaterialPoint::PureShear,
                              "pure shear",
                              "eps_xy prescribed, other stresses zero")
