#pragma once

#include <deal.II/base/symmetric_tensor.h>

#include <ice_impact/material/tsai_wu_yield_surface.h>
#include <ice_impact/utilities/simd_lanes.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace IceImpact
{
  namespace Material
  {
    /**
     * Direction of plastic flow on the Tsai-Wu surface (parameter
     * 'Material models/tsai-wu ice/Flow rule', doc/ice_model.md).
     */
    enum class FlowRule
    {
      /**
       * ε̇p = λ̇ ∂f/∂σ, the normality rule of the paper's "perfect plastic
       * flow theory" (§2): dilatant below p_c, compactive above. Default.
       */
      associated,
      /** ε̇p = λ̇ s: deviatoric flow, the pressure stays elastic. */
      non_dilatant
    };

    /** Result of one Tsai-Wu stress update. */
    struct TsaiWuReturn
    {
      dealii::SymmetricTensor<2, 3> stress;
      /** Δεp, always equal to C⁻¹:(σ_tr - σ). */
      dealii::SymmetricTensor<2, 3> plastic_strain_increment;
      /**
       * Δλ of the Tsai-Wu surface; infinite where the non-dilatant return
       * or the pressure cap removes the whole deviator (s = 0).
       */
      double       plastic_multiplier = 0.;
      unsigned int iterations         = 0;
      bool         plastic            = false;
      /** The tensile pressure cap p >= p_cutoff was active. */
      bool capped = false;
    };

    /** The trial state of a return mapping: pressure, deviator, J2, f. */
    struct TsaiWuTrial
    {
      double                        pressure;
      dealii::SymmetricTensor<2, 3> deviator;
      double                        J2;
      double                        yield_function;
      /** |f| below which the return has converged: 1e-12 of the surface's scale. */
      double tolerance;

      TsaiWuTrial(const dealii::SymmetricTensor<2, 3> &trial_stress, const TsaiWuCoefficients &c)
        : pressure(-dealii::trace(trial_stress) / 3.)
        , deviator(dealii::deviator(trial_stress))
        , J2(0.5 * (deviator * deviator))
        , yield_function(c.yield_function(J2, pressure))
        , tolerance(1e-12 * c.scale())
      {}

      /** Outside the surface (beyond the tolerance): the step is plastic. */
      bool
      plastic() const
      {
        return yield_function > tolerance;
      }
    };

    /**
     * Δλ of the exact backward-Euler return for f = J2 - (a0 + a1 p + a2 p²)
     * of paper Eq. (1) with associated flow and isotropic elasticity
     * (derivation in doc/ice_model.md), for one plastic trial state or for
     * several at once (Number = SimdLanes, one point per lane, each with
     * its own coefficients). With Δεp = Δλ ∂f/∂σ = Δλ (s + (a1 + 2 a2 p)/3 I):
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
     *
     * Lanes: every lane takes exactly the steps of the one-lane iteration;
     * a lane that has converged keeps its Δλ while the others go on, so
     * points of few and of many iterations share a group. Lanes not set in
     * @p active stay at Δλ = 0. @p iterations: the steps of each lane.
     */
    template <typename Number>
    DEAL_II_ALWAYS_INLINE inline Number
    tsai_wu_associated_multiplier(const Number &                  J2_tr,
                                  const Number &                  p_tr,
                                  const Number &                  a0,
                                  const Number &                  a1,
                                  const Number &                  a2,
                                  const Number &                  f_trial,
                                  const Number &                  tolerance,
                                  const double                    bulk_modulus,
                                  const double                    shear_modulus,
                                  typename Lanes<Number>::Mask    active,
                                  Number &                        iterations)
    {
      constexpr unsigned int max_iterations = 300;
      const double           alpha          = 2. * shear_modulus;
      const double           kappa          = bulk_modulus;
      const auto             evaluate       = [&](const Number &x, Number &g, Number &dg) {
        const Number q = 1. + alpha * x;
        const Number d = 1. - 2. * kappa * a2 * x;
        const Number p = (p_tr + kappa * a1 * x) / d;
        const Number m = a1 + 2. * a2 * p;
        g              = J2_tr / (q * q) - (a0 + p * (a1 + a2 * p));
        dg             = -2. * alpha * J2_tr / (q * q * q) - kappa * m * m / d;
      };

      Number lower = 0., upper = std::numeric_limits<double>::infinity();
      Number x = 0., g = f_trial, dg = 0.;
      evaluate(x, g, dg);
      iterations = 0.;
      for (unsigned int it = 0; it < max_iterations; ++it)
        {
          active = active && !(lane_abs(g) <= tolerance);
          if (!any_lane(active))
            break;
          const auto above = g > 0.;
          lower            = lane_select(active && above, x, lower);
          upper            = lane_select(active && !above, x, upper);
          Number next      = lane_select(dg < 0., x - g / dg,
                                    Number(std::numeric_limits<double>::quiet_NaN()));
          next             = lane_select(!(next > lower && next < upper),
                                    lane_select(lane_isfinite(upper), 0.5 * (lower + upper), 2. * lower + 1e-30),
                                    next);
          // No representable progress: x is the root to round-off.
          active = active && !(next == x);
          if (!any_lane(active))
            break;
          x = lane_select(active, next, x);
          Number g_next, dg_next;
          evaluate(x, g_next, dg_next);
          g          = lane_select(active, g_next, g);
          dg         = lane_select(active, dg_next, dg);
          iterations = lane_select(active, iterations + 1., iterations);
        }
      return x;
    }


    /** Stress and plastic strain of the associated return with multiplier @p x. */
    inline TsaiWuReturn
    tsai_wu_associated_result(const TsaiWuTrial &       trial,
                              const TsaiWuCoefficients &c,
                              const double              bulk_modulus,
                              const double              shear_modulus,
                              const double              x,
                              const unsigned int        iterations)
    {
      TsaiWuReturn                        result;
      const double                        q = 1. + 2. * shear_modulus * x;
      const double                        p = (trial.pressure + bulk_modulus * c.a1 * x) /
                       (1. - 2. * bulk_modulus * c.a2 * x);
      const dealii::SymmetricTensor<2, 3> s = trial.deviator / q;
      result.stress                         = s;
      for (unsigned int d = 0; d < 3; ++d)
        result.stress[d][d] -= p;
      result.plastic_strain_increment = x * s;
      const double volumetric         = x * (c.a1 + 2. * c.a2 * p) / 3.;
      for (unsigned int d = 0; d < 3; ++d)
        result.plastic_strain_increment[d][d] += volumetric;
      result.plastic_multiplier = x;
      result.iterations         = iterations;
      result.plastic            = true;
      return result;
    }


    /** The associated return of one trial stress (tsai_wu_associated_multiplier()). */
    inline TsaiWuReturn
    tsai_wu_associated_return(const dealii::SymmetricTensor<2, 3> &trial_stress,
                              const TsaiWuCoefficients &           c,
                              const double                         bulk_modulus,
                              const double                         shear_modulus)
    {
      const TsaiWuTrial trial(trial_stress, c);
      if (!trial.plastic())
        {
          TsaiWuReturn result;
          result.stress = trial_stress;
          return result;
        }
      double       iterations = 0;
      const double x          = tsai_wu_associated_multiplier(trial.J2, trial.pressure, c.a0, c.a1, c.a2,
                                                     trial.yield_function, trial.tolerance, bulk_modulus,
                                                     shear_modulus, true, iterations);
      return tsai_wu_associated_result(trial, c, bulk_modulus, shear_modulus, x, iterations);
    }


    /**
     * Return mapping of the non-dilatant flow rule ε̇p = λ̇ s (doc/ice_model.md,
     * "Non-dilatant return"): the plastic strain is deviatoric, so the
     * pressure is elastic, p = p_tr, and backward Euler s = s_tr - 2GΔλ s
     * scales the trial deviator radially onto the surface at that pressure:
     *
     *   s = s_tr sqrt(J2_allow(p_tr) / J2_tr),   J2_allow = a0 + a1 p + a2 p²,
     *   Δεp = (s_tr - s) / (2G) = Δλ s,   1 + 2GΔλ = sqrt(J2_tr / J2_allow).
     *
     * Closed form, no iteration. Outside [p1, p2], where J2_allow < 0 and
     * the surface has no deviatoric capacity, s = 0 and the point carries
     * the trial pressure elastically: no deviatoric flow can bring it back,
     * so f stays positive there (hydrostatic states beyond the cap p2, and
     * tension below p1 unless the tensile cut-off acts first).
     */
    inline TsaiWuReturn
    tsai_wu_non_dilatant_return(const dealii::SymmetricTensor<2, 3> &trial_stress,
                                const TsaiWuCoefficients &           c,
                                const double                         shear_modulus)
    {
      constexpr double relative_tolerance = 1e-12;

      TsaiWuReturn result;
      const double p_tr = -dealii::trace(trial_stress) / 3.;
      const dealii::SymmetricTensor<2, 3> s_tr = dealii::deviator(trial_stress);
      const double J2_tr = 0.5 * (s_tr * s_tr);
      if (!(c.yield_function(J2_tr, p_tr) > relative_tolerance * c.scale()))
        {
          result.stress = trial_stress;
          return result;
        }
      const double J2_allow = c.yield_limit(p_tr);
      // J2_tr > J2_allow here, so the ratio is < 1 and J2_tr > 0.
      const double ratio = J2_allow > 0. ? std::sqrt(J2_allow / J2_tr) : 0.;
      const dealii::SymmetricTensor<2, 3> s = ratio * s_tr;
      result.stress = s;
      for (unsigned int d = 0; d < 3; ++d)
        result.stress[d][d] -= p_tr;
      result.plastic_strain_increment = (s_tr - s) / (2. * shear_modulus);
      result.plastic_multiplier = ratio > 0. ? (1. / ratio - 1.) / (2. * shear_modulus) :
                                               std::numeric_limits<double>::infinity();
      result.plastic = true;
      return result;
    }


    /** The Tsai-Wu return of @p trial_stress under flow rule @p rule. */
    inline TsaiWuReturn
    tsai_wu_return_mapping(const dealii::SymmetricTensor<2, 3> &trial_stress,
                           const TsaiWuCoefficients &           c,
                           const double                         bulk_modulus,
                           const double                         shear_modulus,
                           const FlowRule                       rule = FlowRule::associated)
    {
      return rule == FlowRule::associated ?
               tsai_wu_associated_return(trial_stress, c, bulk_modulus, shear_modulus) :
               tsai_wu_non_dilatant_return(trial_stress, c, shear_modulus);
    }


    /**
     * The tensile pressure cap of 'Failure/Tensile failure = pressure cap'
     * (doc/ice_model.md, "Tensile pressure cap"): the admissible stresses are
     * f <= 0 and p >= p_cutoff. @p r is the Tsai-Wu return of @p trial_stress;
     * if it ends below the cut-off, the state is returned onto the cap
     * instead, with the cap's flow purely volumetric (normal to the plane
     * p = p_cutoff):
     *
     *   p = p_cutoff,   s = s_tr                        if J2_tr <= J2_allow(p_cutoff),
     *                   s = s_tr sqrt(J2_cap / J2_tr)   otherwise (the corner),
     *
     * with J2_cap = max(0, J2_allow(p_cutoff)). The deviator starts again
     * from the trial, not from the Tsai-Wu return, so that no deviatoric flow
     * occurs inside the surface: for both flow rules this is the exact
     * backward-Euler return onto the two surfaces (in the corner the
     * consistency condition J2_tr/(1 + 2GΔλ)² = J2_allow(p_cutoff) fixes the
     * Tsai-Wu Δλ and the cap takes the rest of the volumetric strain). The
     * plastic strain is C⁻¹:(σ_tr - σ); its volumetric part
     * (p_cutoff - p_tr)/K is the opening ("cracking") strain of the ice.
     */
    inline void
    apply_tensile_pressure_cap(const dealii::SymmetricTensor<2, 3> &trial_stress,
                               const TsaiWuCoefficients &           c,
                               const double                         bulk_modulus,
                               const double                         shear_modulus,
                               const double                         cutoff_pressure,
                               TsaiWuReturn &                       r)
    {
      if (!(-dealii::trace(r.stress) / 3. < cutoff_pressure))
        return;
      const double p_tr = -dealii::trace(trial_stress) / 3.;
      const dealii::SymmetricTensor<2, 3> s_tr = dealii::deviator(trial_stress);
      const double J2_tr  = 0.5 * (s_tr * s_tr);
      const double J2_cap = std::max(0., c.yield_limit(cutoff_pressure));
      double       ratio  = 1.;
      if (J2_tr > J2_cap)
        ratio = J2_cap > 0. ? std::sqrt(J2_cap / J2_tr) : 0.;
      const dealii::SymmetricTensor<2, 3> s = ratio * s_tr;
      r.stress = s;
      for (unsigned int d = 0; d < 3; ++d)
        r.stress[d][d] -= cutoff_pressure;
      r.plastic_strain_increment = (s_tr - s) / (2. * shear_modulus);
      for (unsigned int d = 0; d < 3; ++d)
        r.plastic_strain_increment[d][d] += (cutoff_pressure - p_tr) / (3. * bulk_modulus);
      r.plastic_multiplier = ratio == 1. ? 0. :
                             ratio > 0.  ? (1. / ratio - 1.) / (2. * shear_modulus) :
                                           std::numeric_limits<double>::infinity();
      r.plastic = true;
      r.capped  = true;
    }
  } // namespace Material
} // namespace IceImpact
