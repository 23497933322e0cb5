#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>

namespace IceImpact
{
  namespace Material
  {
    /**
     * Isotropic linear elasticity (Hooke) with density: the part every
     * deformable material model shares. Declares and parses "Density",
     * "Young's modulus" and "Poisson's ratio" in the current subsection.
     */
    struct ElasticConstants
    {
      double density         = 0.;
      double youngs_modulus  = 0.;
      double poissons_ratio  = 0.;
      double bulk_modulus    = 0.; ///< K = E / (3 (1 - 2ν))
      double shear_modulus   = 0.; ///< G = E / (2 (1 + ν))
      double lame_lambda     = 0.; ///< λ = K - 2G/3
      double p_wave_modulus  = 0.; ///< λ + 2G, sets the dilatational wave speed

      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const double              density,
                         const double              youngs_modulus,
                         const double              poissons_ratio);

      /** Reads and checks the entries (E > 0, -1 < ν < 0.5, ρ > 0). */
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /** Set the derived moduli from E and ν (already checked). */
      void
      compute_moduli();

      /** σ + C : Δε (the elastic predictor). */
      dealii::SymmetricTensor<2, 3>
      elastic_predictor(const dealii::SymmetricTensor<2, 3> &stress,
                        const dealii::SymmetricTensor<2, 3> &strain_increment) const
      {
        dealii::SymmetricTensor<2, 3> trial = stress + 2. * shear_modulus * strain_increment;
        const double volumetric = lame_lambda * dealii::trace(strain_increment);
        for (unsigned int d = 0; d < 3; ++d)
          trial[d][d] += volumetric;
        return trial;
      }

      /**
       * Elastic strain energy per volume, ½ σ : C⁻¹ : σ
       * = ½ (σ_m² / K + s:s / (2G)) with σ_m = tr σ / 3.
       */
      double
      strain_energy_density(const dealii::SymmetricTensor<2, 3> &stress) const
      {
        const double                        mean = dealii::trace(stress) / 3.;
        const dealii::SymmetricTensor<2, 3> s    = dealii::deviator(stress);
        return 0.5 * (mean * mean / bulk_modulus + (s * s) / (2. * shear_modulus));
      }

      /** Dilatational wave speed sqrt((λ + 2G) / ρ). */
      double
      wave_speed() const;
      /**
       * Rayleigh surface wave speed c_R, the root in (0, c_s) of
       * (2 - ξ²)² = 4 sqrt(1 - κ² ξ²) sqrt(1 - ξ²), ξ = c_R / c_s,
       * κ = c_s / c_p (e.g. Achenbach 1973, §5.11): the limit of a crack's
       * speed in a brittle solid. 0.926 c_s at ν = 0.3.
       */
      double
      rayleigh_wave_speed() const;
    };
  } // namespace Material
} // namespace IceImpact
