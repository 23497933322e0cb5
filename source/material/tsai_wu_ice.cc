#include <ice_impact/material/tsai_wu_ice.h>
#include <ice_impact/utilities/input_error.h>

#include <array>
#include <cmath>
#include <optional>

namespace IceImpact
{
  namespace Material
  {
    void
    TsaiWuIce::declare_parameters(dealii::ParameterHandler &prm)
    {
      // Paper §3.1: E = 9 500 MPa, nu = 0.3, rho = 900 kg/m^3.
      ElasticConstants::declare_parameters(prm, 900., 9.5e9, 0.3);
      prm.declare_entry(
        "Yield coefficient table",
        YieldCoefficientTable::paper_table_1(),
        dealii::Patterns::Anything(),
        "Tsai-Wu coefficients by temperature, rows 'T, a0, a1, a2' separated by "
        "';' in the paper's units (T [C], a0 [MPa^2], a1 [MPa], a2 [-]). At least "
        "two rows, temperatures strictly monotone. Interpolated linearly in T, "
        "clamped (with a warning) outside the table. Default: paper Table 1 "
        "(strain rate about 4e-3 1/s).");
      prm.declare_entry("Failure evaluation", "mean",
                        dealii::Patterns::Selection("mean|any point"),
                        "'mean': the failure criterion uses the element means of p "
                        "and the plastic strain over its quadrature points (default: "
                        "one decision per element, independent of the quadrature "
                        "rule); 'any point': one point meeting it fails the "
                        "element.");
      prm.declare_entry("Flow rule", "associated",
                        dealii::Patterns::Selection("associated|non-dilatant"),
                        "Direction of plastic flow on the yield surface (doc/"
                        "ice_model.md). 'associated': d(eps_p) = dlambda df/dsigma, "
                        "with a volumetric part (a1 + 2 a2 p)/3 I: the classical normality "
                        "rule of the paper's 'perfect plastic flow theory' (§2), the "
                        "default. 'non-dilatant': d(eps_p) = dlambda s, deviatoric only; "
                        "the pressure stays elastic (p = p_trial) and the deviator is "
                        "scaled radially onto the surface at that pressure, s = s_trial "
                        "sqrt(J2_allow(p)/J2_trial) with J2_allow = a0 + a1 p + a2 p^2 "
                        "(s = 0 where J2_allow <= 0, outside [p1, p2]). Same "
                        "uniaxial-stress strength; different confined paths.");
      IceFailureCriterion::declare_parameters(prm);
    }


    void
    TsaiWuIce::parse_parameters(dealii::ParameterHandler &prm)
    {
      elastic.parse_parameters(prm);
      // Once: the solver asks for the crack speed of every element it sets
      // up, after every erosion (60 bisection steps each cost 14 % of the
      // eroding sphere benchmark, doc/benchmarks.md).
      rayleigh_wave_speed = elastic.rayleigh_wave_speed();
      const std::string entry = "Yield coefficient table";
      table = std::make_unique<YieldCoefficientTable>(
        parse_number_table(prm.get(entry), entry, 4), entry);
      failure_at_mean = prm.get("Failure evaluation") == "mean";
      flow            = prm.get("Flow rule") == "non-dilatant" ? FlowRule::non_dilatant :
                                                                 FlowRule::associated;
      failure.parse_parameters(prm);
    }


    void
    TsaiWuIce::initialize_point(const PointState &state, double *history) const
    {
      const TsaiWuCoefficients c = table->coefficients(state.temperature);
      history[a0_index]          = c.a0;
      history[a1_index]          = c.a1;
      history[a2_index]          = c.a2;
      history[cracked_index]     = 0.;
    }


    void
    TsaiWuIce::finish_update(const SymmetricTensor<2, 3> &trial,
                             const TsaiWuCoefficients &   c,
                             TsaiWuReturn &               r,
                             PointState &                 state,
                             double *                     row) const
    {
      // The cap belongs to the failure criterion (paper Eq. 2's cut-off):
      // off with 'Erosion = false', like the other tensile choices.
      if (failure.enabled &&
          failure.tensile_failure == IceFailureCriterion::TensileFailure::pressure_cap)
        apply_tensile_pressure_cap(trial, c, elastic.bulk_modulus, elastic.shear_modulus,
                                   failure.cutoff_pressure, r);
      state.stress = r.stress;
      if (r.plastic)
        {
          state.plastic_strain += r.plastic_strain_increment;
          state.equivalent_plastic_strain +=
            std::sqrt(2. / 3. * (r.plastic_strain_increment * r.plastic_strain_increment));
        }
      if (failure.enabled &&
          failure.tensile_failure == IceFailureCriterion::TensileFailure::pressure_only &&
          pressure(state.stress) < failure.cutoff_pressure)
        {
          // The tensile stress is released at once; the crack can close.
          row[cracked_index] = 1.;
          state.stress       = SymmetricTensor<2, 3>();
        }
    }


    /**
     * Plastic points of the associated flow rule wait here until there is
     * one per SIMD lane, then iterate together
     * (tsai_wu_associated_multiplier()): elastic points in between do not
     * break the group up.
     */
    class TsaiWuIce::PlasticBatch
    {
    public:
      PlasticBatch(const TsaiWuIce &model, const dealii::ArrayView<PointState> &states, const HistoryView &history)
        : model(model)
        , states(states)
        , history(history)
      {}

      /** Point @p q with its elastic trial; the batch returns once it is full. */
      void
      add(const unsigned int q, const SymmetricTensor<2, 3> &stress, const TsaiWuCoefficients &c,
          const TsaiWuTrial &trial)
      {
        waiting[n_waiting].emplace(Waiting{q, stress, c, trial});
        if (++n_waiting == W)
          return_waiting();
      }

      /** Return the points that wait, one per lane. */
      void
      return_waiting()
      {
        if (n_waiting == 0)
          return;
        double J2[W], p[W], a0[W], a1[W], a2[W], f[W], tolerance[W];
        for (unsigned int l = 0; l < W; ++l)
          {
            // Lanes past the waiting points repeat the first one, inactive.
            const Waiting &w = *waiting[l < n_waiting ? l : 0];
            J2[l]            = w.trial.J2;
            p[l]             = w.trial.pressure;
            a0[l]            = w.c.a0;
            a1[l]            = w.c.a1;
            a2[l]            = w.c.a2;
            f[l]             = w.trial.yield_function;
            tolerance[l]     = w.trial.tolerance;
          }
        using L = Lanes<SimdLanes>;
        SimdLanes       iterations;
        const SimdLanes x = tsai_wu_associated_multiplier(
          L::load(J2), L::load(p), L::load(a0), L::load(a1), L::load(a2), L::load(f), L::load(tolerance),
          model.elastic.bulk_modulus, model.elastic.shear_modulus,
          SimdLanes([&](auto l) { return l < n_waiting ? 1. : 0.; }) > 0., iterations);
        for (unsigned int l = 0; l < n_waiting; ++l)
          {
            const Waiting &w = *waiting[l];
            TsaiWuReturn   r = tsai_wu_associated_result(w.trial, w.c, model.elastic.bulk_modulus,
                                                       model.elastic.shear_modulus, x[l], iterations[l]);
            model.finish_update(w.stress, w.c, r, states[w.q], history[w.q]);
          }
        n_waiting = 0;
      }

    private:
      static constexpr unsigned int W = Lanes<SimdLanes>::size;
      struct Waiting
      {
        unsigned int          q;
        SymmetricTensor<2, 3> stress;
        TsaiWuCoefficients    c;
        TsaiWuTrial           trial;
      };
      const TsaiWuIce &                     model;
      const dealii::ArrayView<PointState> & states;
      const HistoryView &                   history;
      std::array<std::optional<Waiting>, W> waiting;
      unsigned int                          n_waiting = 0;
    };


    void
    TsaiWuIce::update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &increments,
                               const dealii::ArrayView<PointState> &states,
                               const HistoryView &                  history) const
    {
      AssertDimension(increments.size(), states.size());
      PlasticBatch plastic(*this, states, history);
      for (unsigned int q = 0; q < states.size(); ++q)
        {
          PointState &state = states[q];
          double *    row   = history[q];
          if (state.failed)
            {
              state.stress = SymmetricTensor<2, 3>();
              continue;
            }
          if (is_cracked(row))
            {
              update_cracked(increments[q], state);
              continue;
            }
          const SymmetricTensor<2, 3> trial =
            elastic.elastic_predictor(state.stress, increments[q]);
          const TsaiWuCoefficients c = coefficients_of(row);
          TsaiWuReturn r;
          if (flow == FlowRule::associated)
            {
              const TsaiWuTrial t(trial, c);
              if (t.plastic())
                {
                  plastic.add(q, trial, c, t);
                  continue;
                }
              r.stress = trial;
            }
          else
            r = tsai_wu_non_dilatant_return(trial, c, elastic.shear_modulus);
          finish_update(trial, c, r, state, row);
        }
      plastic.return_waiting();
    }


    void
    TsaiWuIce::update_cracked(const SymmetricTensor<2, 3> &increment, PointState &state) const
    {
      // Hydrostatic compression only: p = max(0, p - K tr(Δε)); the whole
      // deviatoric increment is inelastic flow (no shear stress).
      const double p = std::max(0., pressure(state.stress) - elastic.bulk_modulus * dealii::trace(increment));
      state.stress   = -p * dealii::unit_symmetric_tensor<3>();
      const SymmetricTensor<2, 3> flow = dealii::deviator(increment);
      state.plastic_strain += flow;
      state.equivalent_plastic_strain += std::sqrt(2. / 3. * (flow * flow));
    }


    double
    TsaiWuIce::yield_function(const PointState &state, const double *history) const
    {
      return coefficients_of(history).yield_function(second_deviatoric_invariant(state.stress),
                                                   pressure(state.stress));
    }
  } // namespace Material
} // namespace IceImpact

ICE_IMPACT_REGISTER_MATERIAL_MODEL(
  IceImpact::Material::TsaiWuIce,
  "tsai-wu ice",
  "temperature-dependent elastic-perfectly-plastic iceberg ice with the "
  "Tsai-Wu yield surface and the failure criterion of paper Eq. (2)")
