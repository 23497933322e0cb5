#pragma once

#include <ice_impact/material/elastic_material.h>

namespace IceImpact
{
  namespace Material
  {
    /** Isotropic linear elasticity (hypoelastic at finite strain). "linear elastic". */
    class LinearElastic : public ElasticMaterial
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &strain_increments,
                      const dealii::ArrayView<PointState> &                 states,
                      const HistoryView &                                   history) const override;
    };
  } // namespace Material
} // namespace IceImpact
