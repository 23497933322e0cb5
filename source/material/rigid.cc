#include <ice_impact/material/rigid.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace Material
  {
    void
    Rigid::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Density", "7890", dealii::Patterns::Double(),
                        "Mass density [kg/m^3] of the rigid body; must be positive.");
    }


    void
    Rigid::parse_parameters(dealii::ParameterHandler &prm)
    {
      rho = get_number(prm, "Density");
      require(rho > 0, "Density", "must be positive");
    }


    void
    Rigid::update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &increments,
                           const dealii::ArrayView<PointState> &states,
                           const HistoryView &) const
    {
      (void)increments;
      AssertDimension(increments.size(), states.size());
      for (PointState &state : states)
        state.stress = SymmetricTensor<2, 3>();
    }
  } // namespace Material
} // namespace IceImpact

ICE_IMPACT_REGISTER_MATERIAL_MODEL(IceImpact::Material::Rigid,
                                   "rigid",
                                   "rigid body material: mass only, no deformation")
