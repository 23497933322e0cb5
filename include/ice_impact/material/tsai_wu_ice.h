#pragma once

#include <ice_impact/material/elastic_material.h>
#include <ice_impact/material/ice_failure_criterion.h>
#include <ice_impact/material/tsai_wu_return_mapping.h>
#include <ice_impact/material/yield_coefficient_table.h>

#include <memory>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Material
  {
    /**
     * The temperature-dependent elastic-perfectly-plastic iceberg ice of the
     * paper (§2): Hooke elasticity, Tsai-Wu yield surface whose coefficients
     * follow the point's temperature (Table 1, interpolated), associated
     * flow, and the failure criterion of Eq. (2). Registered as
     * "tsai-wu ice". Options for comparisons between codes (doc/ice_model.md):
     * a non-dilatant flow rule ('Flow rule') and a tensile pressure cap
     * instead of tensile erosion ('Failure/Tensile failure = pressure cap').
     */
    class TsaiWuIce : public ElasticMaterial
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /**
       * Positions in a point's history row: the Tsai-Wu coefficients at the
       * point's temperature in SI units (a0 [Pa²], a1 [Pa], a2 [-]; paper
       * Eq. 1, Table 1), stored once so that the time loop never
       * interpolates the table, and the tensile crack flag of 'Tensile
       * failure = pressure only' (1 once cracked: the point then carries
       * hydrostatic compression only, doc/ice_model.md).
       */
      enum History : unsigned int
      {
        a0_index,
        a1_index,
        a2_index,
        cracked_index
      };

      /** Ice melts at 0 °C; the paper's ice lies between -16 and -1 °C. */
      double
      maximum_temperature() const override
      {
        return 0.;
      }

      std::vector<std::string>
      history_names() const override
      {
        return {"tsai_wu_a0_Pa2", "tsai_wu_a1_Pa", "tsai_wu_a2", "cracked"};
      }

      unsigned int
      stress_release_flag() const override
      {
        return cracked_index;
      }

      /** Stores the coefficients at the point's temperature. */
      void
      initialize_point(const PointState &state, double *history) const override;

      void
      update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &strain_increments,
                      const dealii::ArrayView<PointState> &                 states,
                      const HistoryView &                                   history) const override;

      double
      yield_function(const PointState &state, const double *history) const override;

      double
      failure_strain_measure(const PointState &state) const override
      {
        return failure.strain_measure_of(state);
      }

      FailureMode
      failure_mode(const double pressure, const double strain_measure) const override
      {
        return failure.evaluate(pressure, strain_measure);
      }

      FailureMode
      failure_mode(const double pressure, const double tension_pressure,
                   const double strain_measure) const override
      {
        return failure.evaluate(pressure, tension_pressure, strain_measure);
      }

      double
      nonlocal_failure_length() const override
      {
        return failure.nonlocal_tension_length();
      }

      bool
      nonlocal_failure_strain() const override
      {
        return failure.nonlocal_tension_length() > 0 && failure.nonlocal_strain;
      }

      bool
      evaluates_failure_at_mean() const override
      {
        return failure_at_mean;
      }

      double
      crack_speed() const override
      {
        return failure.crack_speed_for(rayleigh_wave_speed);
      }

      double
      fracture_energy() const override
      {
        return failure.crack_band_fracture_energy();
      }

      double
      tensile_strength() const override
      {
        return -failure.cutoff_pressure;
      }

      double
      failure_regularisation_size() const override
      {
        return failure.enabled ? failure.regularisation_size : 0.;
      }

      /** The coefficients of a point prepared by initialize_point(). */
      static TsaiWuCoefficients
      coefficients_of(const double *history)
      {
        return {history[a0_index], history[a1_index], history[a2_index]};
      }

      /** Whether the point of history row @p history has cracked in tension. */
      static bool
      is_cracked(const double *history)
      {
        return history[cracked_index] != 0.;
      }

      const YieldCoefficientTable &
      yield_table() const
      {
        return *table;
      }
      const IceFailureCriterion &
      failure_criterion() const
      {
        return failure;
      }
      FlowRule
      flow_rule() const
      {
        return flow;
      }

    private:
      /**
       * The rest of a point's update once its return @p r of the elastic
       * trial stress @p trial is known: the tensile cap or crack of the
       * failure criterion, stress, plastic strain.
       */
      void
      finish_update(const SymmetricTensor<2, 3> &trial,
                    const TsaiWuCoefficients &   c,
                    TsaiWuReturn &               r,
                    PointState &                 state,
                    double *                     row) const;

      /**
       * Plastic points of the associated flow rule, gathered until there
       * is one per SIMD lane and then returned together (tsai_wu_ice.cc).
       */
      class PlasticBatch;

      /** Stress update of a point cracked in tension ('pressure only'). */
      void
      update_cracked(const SymmetricTensor<2, 3> &increment, PointState &state) const;

      std::unique_ptr<YieldCoefficientTable> table;
      IceFailureCriterion                    failure;
      bool                                   failure_at_mean = true;
      FlowRule                               flow            = FlowRule::associated;
      /** c_R of the elastic constants, for 'Crack speed' in units of c_R. */
      double rayleigh_wave_speed = 0;
    };
  } // namespace Material
} // namespace IceImpact
