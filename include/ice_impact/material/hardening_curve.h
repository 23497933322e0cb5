#pragma once

#include <ice_impact/utilities/simd_lanes.h>

#include <string>
#include <vector>

namespace IceImpact
{
  namespace Material
  {
    /**
     * Piecewise-linear isotropic hardening σ_y(ε_eq) as in LS-DYNA
     * *MAT_PIECEWISE_LINEAR_PLASTICITY: a table of (equivalent plastic
     * strain, yield stress) points starting at ε_eq = 0; beyond the last
     * point the last slope is extended.
     */
    class HardeningCurve
    {
    public:
      /** Bilinear curve: σ_y = yield_stress + tangent_modulus ε_eq. */
      HardeningCurve(const double yield_stress, const double tangent_modulus);

      /**
       * From rows (ε_eq, σ_y): first strain 0, strains strictly increasing,
       * yield stresses positive and non-decreasing. Errors name @p entry.
       */
      HardeningCurve(const std::vector<std::vector<double>> &rows, const std::string &entry);

      /**
       * σ_y(ε_eq), for one point (Number = double) or one per SIMD lane
       * (SimdLanes), with the same arithmetic.
       */
      template <typename Number>
      Number
      yield_stress(const Number &eq_plastic_strain) const;

      /**
       * Exact radial-return increment Δγ for a trial von Mises stress
       * q_trial > σ_y(ε_n): the root of q_trial - 3 G Δγ = σ_y(ε_n + Δγ),
       * found segment by segment (the equation is linear on each one);
       * Number as for yield_stress().
       */
      template <typename Number>
      Number
      plastic_increment(const Number &q_trial, const Number &eq_plastic_strain,
                        const double shear_modulus) const;

    private:
      std::vector<double> strains;
      std::vector<double> stresses;

      double
      slope(const unsigned int segment) const;
    };
  } // namespace Material
} // namespace IceImpact
