#include <ice_impact/material_point/load_path.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace MaterialPoint
  {
    /** Equal normal strains εxx = εyy = εzz = ε_v / 3, no shear. */
    class Hydrostatic : public LoadPath
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Volumetric strain", "-0.03", dealii::Patterns::Double(),
                          "Final volumetric strain eps_v = tr(eps) (negative: "
                          "compression). Beyond the cap of the Tsai-Wu surface "
                          "(p2 = 100 MPa for Table 1) the ice flows at constant p.");
        prm.declare_entry("Number of steps", "200", dealii::Patterns::Integer(1));
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        strain  = get_number(prm, "Volumetric strain");
        n_steps = prm.get_integer("Number of steps");
        require(strain != 0., "Volumetric strain", "must not be zero");
      }
      std::vector<PathSegment>
      segments() const override
      {
        PathSegment s{};
        s.control.fill(Control::strain);
        for (unsigned int d = 0; d < 3; ++d)
          s.increment[d] = strain / 3.;
        s.n_steps = n_steps;
        return {s};
      }

    private:
      double       strain  = -0.03;
      unsigned int n_steps = 200;
    };
  } // namespace MaterialPoint
} // namespace IceImpact

ICE_IMPACT_REGISTER_LOAD_PATH(IceImpact::MaterialPoint::Hydrostatic,
                              "hydrostatic",
                              "equal normal strains, no shear")
