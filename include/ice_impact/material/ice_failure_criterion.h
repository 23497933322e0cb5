#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/material/point_state.h>

namespace IceImpact
{
  namespace Material
  {
    /**
     * Element failure of Liu et al. (2011) as improved by Gao et al. (2015),
     * paper Eq. (2):
     *
     *   ε_f = ε0 + (p / p_ref - shift)²,
     *   fail if p < p_cutoff (tension)  or  ε_eq > ε_f (compression),
     *
     * with p_ref = 1e8 Pa and shift = 0.6 in the paper. ε0 and p_cutoff are
     * not stated by the paper; the defaults (0.01, -2 MPa) are the values
     * used with this criterion in the literature (Gao et al. 2015; see
     * doc/ice_model.md). Declared in subsection "Failure" of the ice model.
     */
    struct IceFailureCriterion
    {
      /** Which plastic strain measure is compared with ε_f. */
      enum class StrainMeasure
      {
        accumulated, ///< sum of sqrt(2/3 Δεp:Δεp) over the steps (default)
        total        ///< sqrt(2/3 εp:εp) of the current plastic strain tensor
      };

      bool          enabled                = true;
      double        initial_failure_strain = 0.01; ///< ε0
      double        reference_pressure     = 1e8;  ///< p_ref [Pa]
      double        pressure_shift         = 0.6;
      double        cutoff_pressure        = -2e6; ///< p_cutoff [Pa]
      StrainMeasure strain_measure         = StrainMeasure::accumulated;
      /** What the tensile cut-off p_cutoff does (doc/ice_model.md). */
      enum class TensileFailure
      {
        /** The element erodes at once (paper §2.3): the default. */
        erode,
        /**
         * The element fades over the time a crack takes to cross it,
         * h_e / v_c, then erodes (the solver's part, see
         * Interface::crack_speed()).
         */
        erode_at_crack_speed,
        /**
         * Crack band (Bažant & Oh 1983): the element's tensile mean stress
         * softens linearly from the cut-off to zero as the volumetric
         * strain grows by 2 G_f / (σ_t h_e), so that it dissipates G_f per
         * unit area of crack (the solver's part, see
         * Interface::fracture_energy()); then it erodes.
         */
        erode_in_crack_band,
        /**
         * The point cracks: from then on it carries hydrostatic compression
         * only, like crushed ice, and erodes by the strain criterion once
         * its deviatoric (flow) strain reaches ε_f.
         */
        pressure_only,
        /**
         * The pressure is limited, p >= p_cutoff, with the shear bounded by
         * the yield surface at the cut-off (apply_tensile_pressure_cap());
         * no tensile erosion, the strain criterion still applies.
         */
        pressure_cap
      };

      TensileFailure tensile_failure = TensileFailure::erode;
      /**
       * Crack speed v_c of 'erode (crack speed)': a fraction of the
       * material's Rayleigh wave speed (crack_speed_of_rayleigh > 0) or,
       * if that is 0, crack_speed [m/s].
       */
      double crack_speed_of_rayleigh = 0.3;
      double crack_speed             = 0.;
      /** G_f [J/m²] of 'erode (crack band)'. */
      double fracture_energy = 1.;
      /**
       * h_ref [m] of the size-regularised strain criterion: an element of
       * size h_e fails at ε_f h_ref / h_e, so that the crushing displacement
       * at failure, ε_f h_e, is that of an element of size h_ref (0: off).
       */
      double regularisation_size = 0.;
      /**
       * ℓ [m] of a non-local tensile test: the cut-off is compared with the
       * element pressure averaged over a length ℓ (the solver's part, see
       * Interface::nonlocal_failure_length()); 0: the element's own
       * pressure (the paper's). The default is the parameter file's.
       */
      double nonlocal_length = 0.1;
      /** Whether the strain criterion, too, reads the averaged strain and pressure. */
      bool nonlocal_strain = true;

      /** ℓ if the tensile test is non-local and erodes, else 0. */
      double
      nonlocal_tension_length() const
      {
        const bool erodes = tensile_failure == TensileFailure::erode ||
                            tensile_failure == TensileFailure::erode_at_crack_speed ||
                            tensile_failure == TensileFailure::erode_in_crack_band;
        return enabled && erodes ? nonlocal_length : 0.;
      }

      /** G_f if the tensile failure softens in a crack band, else 0. */
      double
      crack_band_fracture_energy() const
      {
        return enabled && tensile_failure == TensileFailure::erode_in_crack_band ? fracture_energy : 0.;
      }

      /** v_c [m/s] for a material of Rayleigh wave speed @p c_R; 0 unless the tensile failure fades. */
      double
      crack_speed_for(const double c_R) const
      {
        if (!enabled || tensile_failure != TensileFailure::erode_at_crack_speed)
          return 0.;
        return crack_speed_of_rayleigh > 0 ? crack_speed_of_rayleigh * c_R : crack_speed;
      }

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /** ε_f(p) of Eq. (2). */
      double
      failure_strain(const double p) const
      {
        const double x = p / reference_pressure - pressure_shift;
        return initial_failure_strain + x * x;
      }

      /** The strain measure of @p state that enters the criterion. */
      double
      strain_measure_of(const PointState &state) const;

      /** Evaluate Eq. (2) at pressure @p p and strain measure @p eps_eq. */
      FailureMode
      evaluate(const double p, const double eps_eq) const
      {
        return evaluate(p, p, eps_eq);
      }

      /**
       * Eq. (2) with the tensile test on @p p_tension (a non-local
       * pressure, doc/ice_model.md, "Non-local failure") and the strain
       * criterion ε_eq > ε_f(p) at @p p.
       */
      FailureMode
      evaluate(const double p, const double p_tension, const double eps_eq) const
      {
        if (!enabled)
          return FailureMode::none;
        if (p_tension < cutoff_pressure && (tensile_failure == TensileFailure::erode ||
                                    tensile_failure == TensileFailure::erode_at_crack_speed ||
                                    tensile_failure == TensileFailure::erode_in_crack_band))
          return FailureMode::tension;
        if (eps_eq > failure_strain(p))
          return FailureMode::plastic_strain;
        return FailureMode::none;
      }
    };
  } // namespace Material
} // namespace IceImpact
