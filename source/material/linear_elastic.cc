#include <ice_impact/material/linear_elastic.h>

namespace IceImpact
{
  namespace Material
  {
    void
    LinearElastic::declare_parameters(dealii::ParameterHandler &prm)
    {
      // Defaults are the paper's ice elasticity (§3.1), handy for elastic tests.
      ElasticConstants::declare_parameters(prm, 900., 9.5e9, 0.3);
    }


    void
    LinearElastic::parse_parameters(dealii::ParameterHandler &prm)
    {
      elastic.parse_parameters(prm);
    }


    void
    LinearElastic::update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &increments,
                                   const dealii::ArrayView<PointState> &states,
                                   const HistoryView &) const
    {
      AssertDimension(increments.size(), states.size());
      for (unsigned int q = 0; q < states.size(); ++q)
        states[q].stress = states[q].failed ?
                             SymmetricTensor<2, 3>() :
                             elastic.elastic_predictor(states[q].stress, increments[q]);
    }
  } // namespace Material
} // namespace IceImpact

ICE_IMPACT_REGISTER_MATERIAL_MODEL(IceImpact::Material::LinearElastic,
                                   "linear elastic",
                                   "isotropic linear elasticity (Hooke)")
