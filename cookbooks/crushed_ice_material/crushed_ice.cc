// A material model as a plugin: crushed ice with a Mohr-Coulomb-type
// residual strength (cookbooks/crushed_ice_material/doc.md). Built as a
// shared library of its own and loaded by the parameter file's
// 'Additional shared libraries' entry; no file of IceImpact changes.
#include <ice_impact/material/elastic_material.h>
#include <ice_impact/material/material_model.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace CrushedIce
{
  using dealii::SymmetricTensor;
  using namespace IceImpact;

  /**
   * Drucker-Prager plasticity fitted to the Mohr-Coulomb compression
   * meridian (Chen & Mizuno 1990, "Nonlinear analysis in soil mechanics"):
   * with p = -tr σ / 3 (compression positive) and J2 of the
   * deviator s,
   *   f = sqrt(J2) - (k + 3 α p),
   *   α = 2 sin φ / (sqrt(3) (3 - sin φ)),  k = 6 c cos φ / (sqrt(3) (3 - sin φ)),
   * so that uniaxial compression yields at the Mohr-Coulomb strength
   * 2 c cos φ / (1 - sin φ). The flow is non-dilatant (the return is
   * radial in the deviatoric plane at fixed p: crushed ice compacts, it
   * does not swell), and beyond the apex p < -k / (3 α) the stress is
   * the apex: the rubble takes no more tension than its cohesion allows.
   * The model never fails: crushed ice keeps its residual strength, where
   * the paper's Tsai-Wu ice (Eq. 2) erodes.
   */
  class Model : public Material::ElasticMaterial
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      // Intact ice's elasticity (paper §3.1).
      Material::ElasticConstants::declare_parameters(prm, 900., 9.5e9, 0.3);
      prm.declare_entry("Cohesion", "0.5e6", dealii::Patterns::Double(0),
                        "Mohr-Coulomb cohesion c of the crushed ice [Pa].");
      prm.declare_entry("Friction angle", "30", dealii::Patterns::Double(0, 89),
                        "Mohr-Coulomb friction angle phi [degrees].");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      elastic.parse_parameters(prm);
      const double c   = get_number(prm, "Cohesion");
      const double phi = get_number(prm, "Friction angle") * M_PI / 180.;
      require(c >= 0, "Cohesion", "must not be negative");
      require(phi >= 0 && phi < M_PI / 2, "Friction angle", "must lie in [0, 90) degrees");
      alpha = 2 * std::sin(phi) / (std::sqrt(3.) * (3 - std::sin(phi)));
      k     = 6 * c * std::cos(phi) / (std::sqrt(3.) * (3 - std::sin(phi)));
    }

    void
    update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &increments,
                    const dealii::ArrayView<Material::PointState> &      states,
                    const Material::HistoryView &) const override
    {
      const double G = elastic.shear_modulus, K = elastic.bulk_modulus;
      for (unsigned int q = 0; q < states.size(); ++q)
        {
          Material::PointState &point = states[q];
          if (point.failed)
            {
              point.stress = SymmetricTensor<2, 3>();
              continue;
            }
          const SymmetricTensor<2, 3> trial = elastic.elastic_predictor(point.stress, increments[q]);
          const double                p     = -dealii::trace(trial) / 3;
          const SymmetricTensor<2, 3> s     = dealii::deviator(trial);
          const double                root  = std::sqrt(0.5 * (s * s));
          const double                limit = k + 3 * alpha * p;
          if (root <= limit)
            {
              point.stress = trial;
              continue;
            }
          // Deviatoric return at fixed p, or to the apex (limit < 0).
          const double                scale   = std::max(limit, 0.) / root;
          const double                p_new   = limit < 0 && alpha > 0 ? -k / (3 * alpha) : p;
          const SymmetricTensor<2, 3> s_new   = scale * s;
          const SymmetricTensor<2, 3> d_plastic =
            (s - s_new) / (2 * G) +
            (p_new - p) / (3 * K) * dealii::unit_symmetric_tensor<3>(); // opening at the apex
          point.stress = s_new - p_new * dealii::unit_symmetric_tensor<3>();
          point.plastic_strain += d_plastic;
          point.equivalent_plastic_strain += std::sqrt(2. / 3. * (d_plastic * d_plastic));
        }
    }

    double
    yield_function(const Material::PointState &state, const double *) const override
    {
      const SymmetricTensor<2, 3> s = dealii::deviator(state.stress);
      return std::sqrt(0.5 * (s * s)) - (k - alpha * dealii::trace(state.stress));
    }

  private:
    double alpha = 0, k = 0;
  };
} // namespace CrushedIce

ICE_IMPACT_REGISTER_MATERIAL_MODEL(CrushedIce::Model,
                                   "crushed ice",
                                   "crushed ice with a Mohr-Coulomb-type residual strength "
                                   "(Drucker-Prager, non-dilatant); a plugin of "
                                   "cookbooks/crushed_ice_material")
