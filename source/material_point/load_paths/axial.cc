#include <ice_impact/material_point/load_path.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace MaterialPoint
  {
    /**
     * ε_xx prescribed; the other components either stress-free (uniaxial
     * stress: unconfined compression) or strain-free (uniaxial strain:
     * confined compression), as chosen by @p lateral.
     */
    template <Control lateral>
    class Axial : public LoadPath
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Axial strain", "-0.01", dealii::Patterns::Double(),
                          "Final strain eps_xx (negative: compression).");
        prm.declare_entry("Number of steps", "200", dealii::Patterns::Integer(1));
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        strain  = get_number(prm, "Axial strain");
        n_steps = prm.get_integer("Number of steps");
        require(strain != 0., "Axial strain", "must not be zero");
      }
      std::vector<PathSegment>
      segments() const override
      {
        PathSegment s{};
        s.control.fill(lateral);
        s.control[0]   = Control::strain;
        s.increment[0] = strain;
        s.n_steps      = n_steps;
        return {s};
      }

    private:
      double       strain  = -0.01;
      unsigned int n_steps = 200;
    };

    using UniaxialStress = Axial<Control::stress>;
    using UniaxialStrain = Axial<Control::strain>;
  } // namespace MaterialPoint
} // namespace IceImpact

ICE_IMPACT_REGISTER_LOAD_PATH(IceImpact::MaterialPoint::UniaxialStress,
                              "uniaxial stress",
                              "eps_xx prescribed, other stresses zero")
ICE_IMPACT_REGISTER_LOAD_PATH(IceImpact::MaterialPoint::UniaxialStrain,
                              "uniaxial strain",
                              "eps_xx prescribed, other strains zero (confined compression)")
