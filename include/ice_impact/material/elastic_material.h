#pragma once

#include <ice_impact/material/elastic_constants.h>
#include <ice_impact/material/material_model.h>

namespace IceImpact
{
  namespace Material
  {
    /**
     * Common base of the deformable models with isotropic linear
     * elasticity: density, wave modulus and elastic energy come from the
     * ElasticConstants member that the derived model parses.
     */
    class ElasticMaterial : public Interface
    {
    public:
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
      double
      lame_lambda() const override
      {
        return elastic.lame_lambda;
      }
      double
      strain_energy_density(const SymmetricTensor<2, 3> &stress) const override
      {
        return elastic.strain_energy_density(stress);
      }
      const ElasticConstants &
      elastic_constants() const
      {
        return elastic;
      }
      const ElasticConstants *
      isotropic_elasticity() const override
      {
        return &elastic;
      }

    protected:
      ElasticConstants elastic;
    };
  } // namespace Material
} // namespace IceImpact
