#include <ice_impact/material_point/load_path.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace MaterialPoint
  {
    /**
     * The triaxial test of Gagnon & Gammon (1995) behind Table 1: first a
     * hydrostatic confining pressure (stress-controlled), then axial
     * shortening ε_xx with the lateral stresses held at -p_conf.
     */
    class TriaxialCompression : public LoadPath
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Confining pressure", "10e6", dealii::Patterns::Double(0),
                          "Lateral pressure p_conf [Pa], applied first, then held.");
        prm.declare_entry("Confining steps", "20", dealii::Patterns::Integer(1));
        prm.declare_entry("Axial strain", "-0.01", dealii::Patterns::Double(),
                          "Strain change of eps_xx after confinement (negative: "
                          "compression).");
        prm.declare_entry("Number of steps", "200", dealii::Patterns::Integer(1));
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        confining        = get_number(prm, "Confining pressure");
        confining_steps  = prm.get_integer("Confining steps");
        strain           = get_number(prm, "Axial strain");
        n_steps          = prm.get_integer("Number of steps");
        require(strain != 0., "Axial strain", "must not be zero");
      }
      std::vector<PathSegment>
      segments() const override
      {
        PathSegment confine{};
        confine.control.fill(Control::stress);
        for (unsigned int d = 0; d < 3; ++d)
          confine.increment[d] = -confining;
        confine.n_steps = confining_steps;

        PathSegment shorten{};
        shorten.control.fill(Control::stress);
        shorten.control[0]   = Control::strain;
        shorten.increment[0] = strain;
        shorten.n_steps      = n_steps;
        return {confine, shorten};
      }

    private:
      double       confining       = 10e6;
      unsigned int confining_steps = 20;
      double       strain          = -0.01;
      unsigned int n_steps         = 200;
    };
  } // namespace MaterialPoint
} // namespace IceImpact

ICE_IMPACT_REGISTER_LOAD_PATH(IceImpact::MaterialPoint::TriaxialCompression,
                              "triaxial compression",
                              "confining pressure, then eps_xx with lateral stresses held")
