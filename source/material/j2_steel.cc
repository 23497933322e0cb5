#include <ice_impact/material/j2_steel.h>
#include <ice_impact/utilities/input_error.h>
#include <ice_impact/utilities/simd_lanes.h>
#include <ice_impact/utilities/symmetric_lanes.h>

#include <cmath>

namespace IceImpact
{
  namespace Material
  {
    void
    J2Steel::declare_parameters(dealii::ParameterHandler &prm)
    {
      // Paper Table 2: rho 7890, nu 0.3; E read as 2.1e11 Pa (the table's
      // "2.1 GPa" is a typo: such steel would be softer than the ice).
      ElasticConstants::declare_parameters(prm, 7890., 2.1e11, 0.3);
      prm.declare_entry("Yield stress", "285e6", dealii::Patterns::Double(),
                        "Initial yield stress [Pa] (paper Table 2: 285 MPa). Used with "
                        "'Tangent modulus' when no hardening table is given.");
      prm.declare_entry("Tangent modulus", "1e9", dealii::Patterns::Double(),
                        "Slope of the bilinear hardening curve d(sigma_y)/d(eps_eq) "
                        "[Pa]. The paper gives none; 1 GPa is our documented choice.");
      prm.declare_entry("Hardening table", "", dealii::Patterns::Anything(),
                        "Optional piecewise-linear hardening, rows 'eps_eq, sigma_y "
                        "[Pa]' separated by ';', starting at eps_eq = 0; beyond the "
                        "last row the last slope continues. Empty: bilinear from "
                        "'Yield stress' and 'Tangent modulus'.");
      prm.declare_entry("Failure strain", "0.2", dealii::Patterns::Double(),
                        "Equivalent plastic strain at which an element fails and is "
                        "eroded (paper Table 2: 0.2).");
      prm.declare_entry("Erosion", "true", dealii::Patterns::Bool(),
                        "Whether elements reaching the failure strain are eroded.");
    }


    void
    J2Steel::parse_parameters(dealii::ParameterHandler &prm)
    {
      elastic.parse_parameters(prm);
      const std::string table = prm.get("Hardening table");
      if (table.find_first_not_of(" \t") == std::string::npos)
        {
          const double yield_stress    = get_number(prm, "Yield stress");
          const double tangent_modulus = get_number(prm, "Tangent modulus");
          require(yield_stress > 0, "Yield stress", "must be positive");
          require(tangent_modulus >= 0, "Tangent modulus",
                  "must not be negative (softening is not supported)");
          curve = std::make_unique<HardeningCurve>(yield_stress, tangent_modulus);
        }
      else
        curve = std::make_unique<HardeningCurve>(
          parse_number_table(table, "Hardening table", 2), "Hardening table");
      failure_strain = get_number(prm, "Failure strain");
      erosion        = prm.get_bool("Erosion");
      require(failure_strain > 0, "Failure strain", "must be positive");
    }


    namespace
    {
      /**
       * The radial return of Lanes<Number>::size points at once, one per
       * lane (Number = SimdLanes), or of one point (double) with the same
       * arithmetic: the elastic trial σ_tr = σ + C : Δε, and where its von
       * Mises stress q_tr exceeds σ_y(ε_eq) the deviator shrinks along its
       * own direction, σ = σ_tr - 3 G Δγ s_tr / q_tr, Δεp = Δγ (3/2)
       * s_tr / q_tr (doc/steel_model.md). A failed point carries no stress.
       */
      template <typename Number>
      void
      radial_return(const ElasticConstants &elastic, const HardeningCurve &curve,
                    const SymmetricTensor<2, 3> *increments, PointState *states)
      {
        using L                   = Lanes<Number>;
        constexpr unsigned int W  = L::size;
        const auto             in = [](const auto &value) {
          double v[W];
          for (unsigned int l = 0; l < W; ++l)
            v[l] = value(l);
          return L::load(v);
        };
        const double G = elastic.shear_modulus, two_G = 2. * G;
        Number       trial[6], s[6];
        Number       volumetric = 0.;
        for (unsigned int d = 0; d < 3; ++d)
          volumetric += in([&](const unsigned int l) { return increments[l].access_raw_entry(d); });
        volumetric = elastic.lame_lambda * volumetric;
        for (unsigned int k = 0; k < 6; ++k)
          {
            trial[k] = in([&](const unsigned int l) { return states[l].stress.access_raw_entry(k); }) +
                       two_G * in([&](const unsigned int l) { return increments[l].access_raw_entry(k); });
            if (k < 3)
              trial[k] += volumetric;
          }
        const Number mean = (trial[0] + trial[1] + trial[2]) / 3.;
        for (unsigned int k = 0; k < 6; ++k)
          s[k] = k < 3 ? Number(trial[k] - mean) : trial[k];
        const Number q_trial = lane_sqrt(1.5 * SymmetricLanes::contract(s, s));
        const Number e_n     = in([&](const unsigned int l) { return states[l].equivalent_plastic_strain; });
        const auto   elastic_step = q_trial <= curve.yield_stress(e_n);

        Number dgamma(0.), shrink(1.), flow(0.);
        if (!all_lanes(elastic_step))
          {
            // Elastic lanes compute numbers they do not keep.
            dgamma = curve.plastic_increment(q_trial, e_n, G);
            shrink = 1. - 3. * G * dgamma / q_trial;
            flow   = 1.5 * dgamma / q_trial;
          }
        for (unsigned int l = 0; l < W; ++l)
          {
            PointState &state = states[l];
            if (state.failed)
              state.stress = SymmetricTensor<2, 3>();
            else if (lane_set(elastic_step, l))
              for (unsigned int k = 0; k < 6; ++k)
                state.stress.access_raw_entry(k) = L::get(trial[k], l);
            else
              {
                const double s_l = L::get(shrink, l), flow_l = L::get(flow, l);
                for (unsigned int k = 0; k < 6; ++k)
                  {
                    const double deviator = L::get(s[k], l);
                    state.stress.access_raw_entry(k) = L::get(trial[k], l) - (1. - s_l) * deviator;
                    state.plastic_strain.access_raw_entry(k) += flow_l * deviator;
                  }
                state.equivalent_plastic_strain += L::get(dgamma, l);
              }
          }
      }
    } // namespace


    void
    J2Steel::update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &increments,
                             const dealii::ArrayView<PointState> &states,
                             const HistoryView &) const
    {
      AssertDimension(increments.size(), states.size());
      constexpr unsigned int W = Lanes<SimdLanes>::size;
      const unsigned int     n = states.size();
      unsigned int           q = 0;
      for (; q + W <= n; q += W)
        radial_return<SimdLanes>(elastic, *curve, &increments[q], &states[q]);
      for (; q < n; ++q)
        radial_return<double>(elastic, *curve, &increments[q], &states[q]);
    }


    double
    J2Steel::yield_function(const PointState &state, const double *) const
    {
      return std::sqrt(3. * second_deviatoric_invariant(state.stress)) -
             curve->yield_stress(state.equivalent_plastic_strain);
    }


    FailureMode
    J2Steel::failure_mode(const double, const double strain_measure) const
    {
      return (erosion && strain_measure >= failure_strain) ? FailureMode::plastic_strain :
                                                             FailureMode::none;
    }
  } // namespace Material
} // namespace IceImpact

ICE_IMPACT_REGISTER_MATERIAL_MODEL(
  IceImpact::Material::J2Steel,
  "j2 steel",
  "von Mises plasticity with piecewise-linear isotropic hardening and erosion at "
  "a failure strain (LS-DYNA *MAT_PIECEWISE_LINEAR_PLASTICITY; paper Table 2)")
