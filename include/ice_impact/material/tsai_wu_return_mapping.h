#pragma once

#include <deal.II/base/symmetric_tensor.h>

#include <ice_impact/material/tsai_wu_yield_surface.h>

#include <cmath>

namespace IceImpact
{
  namespace Material
  {
    /** Result of one Tsai-Wu stress update. */
    struct TsaiWuReturn
    {
      dealii::SymmetricTensor<2, 3> stress;
      dealii::SymmetricTensor<2, 3> plastic_strain_increment;
      double                        plastic_multiplier = 0.; ///< Δλ
      unsigned int                  iterations         = 0;
      bool                          plastic            = false;
    };

    /**
     * Exact backward-Euler return mapping for f = J2 - (a0 + a1 p + a2 p²)
     * with associated flow and isotropic elasticity (SPEC §1; derivation in
     * doc/ice_model.md). With Δεp = Δλ ∂f/∂σ = Δλ (s + (a1 + 2 a2 p)/3 I):
     *
     *   s = s_tr / (1 + 2 G Δλ),   p = (p_tr + K a1 Δλ) / (1 - 2 K a2 Δλ),
     *   g(Δλ) = J2_tr / (1 + 2 G Δλ)² - (a0 + a1 p + a2 p²) = 0.
     *
     * Writing u = p - p_c one finds u = u_tr / (1 - 2 K a2 Δλ), so
     *   g(Δλ) = J2_tr/(1 + 2GΔλ)² + |a2| u_tr²/(1 - 2Ka2Δλ)² - J2_max,
     * a sum of convex, decreasing functions: g has exactly one root and
     * Newton's method started at Δλ = 0 (where g > 0) increases monotonically
     * towards it. Bisection on the bracket guards against round-off; the
     * update cannot fail and never produces NaN for finite input.
     */
    inline TsaiWuReturn
    tsai_wu_return_mapping(const dealii::SymmetricTensor<2, 3> &trial_stress,
                           const TsaiWuCoefficients &           c,
                           const double                         bulk_modulus,
                           const double                         shear_modulus)
    {
      constexpr double relative_tolerance = 1e-12;
      constexpr unsigned int max_iterations = 300;

      TsaiWuReturn result;
      const double p_tr = -dealii::trace(trial_stress) / 3.;
      const dealii::SymmetricTensor<2, 3> s_tr = dealii::deviator(trial_stress);
      const double J2_tr = 0.5 * (s_tr * s_tr);
      const double tolerance = relative_tolerance * c.scale();

      const double f_trial = c.yield_function(J2_tr, p_tr);
      if (!(f_trial > tolerance))
        {
          result.stress = trial_stress;
          return result;
        }

      const double alpha = 2. * shear_modulus;
      const double kappa = bulk_modulus;
      // g and its derivative at Δλ = x (see the comment above).
      const auto evaluate = [&](const double x, double &g, double &dg) {
        const double q = 1. + alpha * x;
        const double d = 1. - 2. * kappa * c.a2 * x;
        const double p = (p_tr + kappa * c.a1 * x) / d;
        const double m = c.a1 + 2. * c.a2 * p;
        g  = J2_tr / (q * q) - c.yield_limit(p);
        dg = -2. * alpha * J2_tr / (q * q * q) - kappa * m * m / d;
      };

      double lower = 0., upper = std::numeric_limits<double>::infinity();
      double x = 0., g = f_trial, dg = 0.;
      evaluate(x, g, dg);
      unsigned int it = 0;
      for (; it < max_iterations; ++it)
        {
          if (std::abs(g) <= tolerance)
            break;
          if (g > 0.)
            lower = x;
          else
            upper = x;
          double next = (dg < 0.) ? x - g / dg : std::numeric_limits<double>::quiet_NaN();
          // Safeguard: stay strictly inside the bracket, else bisect (or
          // expand the bracket while no upper bound is known yet).
          if (!(next > lower && next < upper))
            next = std::isfinite(upper) ? 0.5 * (lower + upper) : 2. * lower + 1e-30;
          if (next == x) // no representable progress: x is the root to round-off
            break;
          x = next;
          evaluate(x, g, dg);
        }

      const double q = 1. + alpha * x;
      const double p = (p_tr + kappa * c.a1 * x) / (1. - 2. * kappa * c.a2 * x);
      const dealii::SymmetricTensor<2, 3> s = s_tr / q;
      result.stress = s;
      for (unsigned int d = 0; d < 3; ++d)
        result.stress[d][d] -= p;
      result.plastic_strain_increment = x * s;
      const double volumetric = x * (c.a1 + 2. * c.a2 * p) / 3.;
      for (unsigned int d = 0; d < 3; ++d)
        result.plastic_strain_increment[d][d] += volumetric;
      result.plastic_multiplier = x;
      result.iterations         = it;
      result.plastic            = true;
      return result;
    }
  } // namespace Material
} // namespace IceImpact
