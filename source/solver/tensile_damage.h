#pragma once

// Tensile damage of a one-point hexahedron (doc/ice_model.md, "Tensile
// failure at crack speed" and "Crack band"): the growth of d and the faded
// stress the element acts with, for the kernel of element_kernel.cc.

#include <ice_impact/material/crack_band.h>
#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/utilities/simd_lanes.h>

#include <algorithm>

#include <ice_impact/utilities/symmetric_lanes.h>

namespace IceImpact
{
  namespace Solver
  {
    namespace TensileDamage
    {
      using dealii::SymmetricTensor;
      using SymmetricLanes::column;
      using SymmetricLanes::row;

      /**
       * Eq. 2's test of element @p e on its (mean) state: the pressure and
       * strain measure of the element, or with a non-local criterion the
       * averaged measures of the step's start (doc/ice_model.md, "Non-local
       * failure").
       */
      inline Material::FailureMode
      element_failure(const Material::Interface &model, const ElementArrays &elements, const unsigned int e,
                      const bool nonlocal, const bool nonlocal_strain)
      {
        const Material::PointState &state     = elements.states[e];
        const double                p         = Material::pressure(state.stress);
        const double                p_tension = nonlocal ? elements.nonlocal_pressure[e] : p;
        return nonlocal_strain ?
                 model.failure_mode(p_tension, p_tension, elements.nonlocal_strain[e]) :
                 model.failure_mode(p, p_tension, model.failure_strain_measure(state) * elements.failure_strain_scale[e]);
      }

      /**
       * Tensile failure as a process (doc/ice_model.md): once the tensile
       * criterion has held, the damage d of element @p e grows -- at crack
       * speed by fade_rate Δt each step, whatever the stress does then (the
       * crack has formed); in a crack band with the energy-equivalent
       * strain -- and the element erodes when d reaches 1. Returns this
       * step's d; a tensile @p failure waits for d = 1, one by plastic
       * strain stays.
       */
      inline double
      grown_damage(const Material::Interface &model, const Material::CrackBand &crack_band,
                   const ElementArrays &elements, const unsigned int e, const double dt,
                   Material::FailureMode &failure)
      {
        const double d = elements.fade[e];
        if ((elements.fade_rate[e] == 0. && elements.softening_strain[e] == 0.) ||
            (d == 0. && failure != Material::FailureMode::tension))
          return d;
        const double grown =
          elements.fade_rate[e] > 0. ?
            std::min(1., d + elements.fade_rate[e] * dt) :
            std::max(d, crack_band.damage(elements.softening_strain[e],
                                          crack_band.equivalent_strain(
                                            model.strain_energy_density(elements.states[e].stress))));
        if (grown == 1.)
          failure = Material::FailureMode::tension;
        else if (failure == Material::FailureMode::tension)
          failure = Material::FailureMode::none;
        return grown;
      }

      /**
       * A fading element acts with (1 - d) σ + d min(σ_m, 0) I: the crack
       * releases tension and shear, closed it carries compression; the
       * model keeps the undamaged σ. Fades @p old_stress and @p stress (the
       * undamaged σ at the step's start and end) with d_old and d_new, and
       * books per lane the energy the growth of d releases, Δd (w(σ) -
       * w(σ_c)) V with w at the mean of the step's start and end
       * (trapezoidal: a crack band softens over few steps while w grows fast).
       */
      template <typename Number>
      void
      apply_fade(const Material::Interface &model, const double (&fade_old)[Lanes<Number>::size],
                 const double (&fade_new)[Lanes<Number>::size], const Number &volume,
                 Number (&old_stress)[6], Number (&stress)[6],
                 double (&dissipation)[Lanes<Number>::size])
      {
        using Lane = Lanes<Number>;
        for (unsigned int l = 0; l < Lane::size; ++l)
          if (fade_new[l] > fade_old[l])
            {
              const auto released = [&](const Number *values) {
                SymmetricTensor<2, 3> sigma, compression;
                for (unsigned int k = 0; k < 6; ++k)
                  sigma[row[k]][column[k]] = Lane::get(values[k], l);
                const double mean = std::min(trace(sigma) / 3., 0.);
                for (unsigned int d = 0; d < 3; ++d)
                  compression[d][d] = mean;
                return model.strain_energy_density(sigma) - model.strain_energy_density(compression);
              };
              dissipation[l] = (fade_new[l] - fade_old[l]) * Lane::get(volume, l) * 0.5 *
                               (released(old_stress) + released(stress));
            }
        const auto faded = [](Number *sigma, const Number d) {
          const Number mean   = (sigma[0] + sigma[1] + sigma[2]) * (1. / 3.);
          const Number closed = -lane_max(-mean, Number(0.));
          for (unsigned int k = 0; k < 6; ++k)
            sigma[k] = (1. - d) * sigma[k] + (k < 3 ? d * closed : Number(0.));
        };
        faded(stress, Lane::load(fade_new));
        faded(old_stress, Lane::load(fade_old));
      }
    } // namespace TensileDamage
  } // namespace Solver
} // namespace IceImpact
