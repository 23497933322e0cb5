#include <ice_impact/material/j2_steel.h>
#include <ice_impact/utilities/input_error.h>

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


    void
    J2Steel::update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &increments,
                             const dealii::ArrayView<PointState> &states,
                             const HistoryView &) const
    {
      AssertDimension(increments.size(), states.size());
      const double G = elastic.shear_modulus;
      for (unsigned int q = 0; q < states.size(); ++q)
        {
          PointState &state = states[q];
          if (state.failed)
            {
              state.stress = SymmetricTensor<2, 3>();
              continue;
            }
          const SymmetricTensor<2, 3> trial = elastic.elastic_predictor(state.stress, increments[q]);
          const SymmetricTensor<2, 3> s     = dealii::deviator(trial);
          const double                q_tr  = std::sqrt(1.5 * (s * s));
          if (q_tr <= curve->yield_stress(state.equivalent_plastic_strain))
            {
              state.stress = trial;
              continue;
            }
          const double dgamma = curve->plastic_increment(q_tr, state.equivalent_plastic_strain, G);
          // Radial return: the deviator shrinks along its own direction,
          // Δεp = Δγ (3/2) s_tr / q_tr.
          const double shrink = 1. - 3. * G * dgamma / q_tr;
          state.stress        = trial - (1. - shrink) * s;
          state.plastic_strain += (1.5 * dgamma / q_tr) * s;
          state.equivalent_plastic_strain += dgamma;
        }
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
