#pragma once

#include <limits>

namespace IceImpact
{
  namespace Material
  {
    /**
     * Coefficients of the 'Tsai-Wu' yield function of Derradji-Aouat (2000),
     * paper Eq. (1):  f = J2 - (a0 + a1 p + a2 p²),  in SI units
     * (a0 [Pa²], a1 [Pa], a2 [-]); p compression positive.
     * With a2 < 0 the surface is an ellipse in (p, sqrt(J2)).
     */
    struct TsaiWuCoefficients
    {
      double a0 = 0.;
      double a1 = 0.;
      double a2 = 0.;

      /** The J2 the surface allows at pressure p: a0 + a1 p + a2 p². */
      double
      yield_limit(const double p) const
      {
        return a0 + p * (a1 + a2 * p);
      }

      /** f(J2, p) = J2 - yield_limit(p); f <= 0 is admissible. */
      double
      yield_function(const double J2, const double p) const
      {
        return J2 - yield_limit(p);
      }

      /** Pressure of the widest point, p_c = -a1 / (2 a2) (infinite if a2 = 0). */
      double
      apex_pressure() const
      {
        return a2 < 0. ? -a1 / (2. * a2) : std::numeric_limits<double>::infinity();
      }

      /**
       * A stress-squared scale of the surface for relative tolerances: the
       * largest J2 on an elliptic surface, a0 otherwise.
       */
      double
      scale() const
      {
        return a2 < 0. ? yield_limit(apex_pressure()) : a0;
      }
    };

    /** Convert a row given in the paper's units (MPa², MPa, -) to SI. */
    inline TsaiWuCoefficients
    tsai_wu_from_paper_units(const double a0_MPa2, const double a1_MPa, const double a2)
    {
      return {a0_MPa2 * 1e12, a1_MPa * 1e6, a2};
    }
  } // namespace Material
} // namespace IceImpact
