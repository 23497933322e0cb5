#pragma once

#include <ice_impact/material/elastic_constants.h>
#include <ice_impact/material/material_model.h>

namespace IceImpact
{
  namespace Material
  {
    /** Isotropic linear elasticity (hypoelastic at finite strain). "linear elastic". */
    class LinearElastic : public Interface
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      double
      density() const override
      {
        return elastic.density;
      }
      double
      p_wave_modulus() const override
      {
        return elastic.p_wave_modulus;
      }
      void
      update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &strain_increments,
                      const dealii::ArrayView<PointState> &states) const override;
      double
      strain_energy_density(const SymmetricTensor<2, 3> &stress) const override
      {
        return elastic.strain_energy_density(stress);
      }

    private:
      ElasticConstants elastic;
    };
  } // namespace Material
} // namespace IceImpact
