// The Tsai-Wu ice model returns its plastic points several at a time, one
// per SIMD lane (TsaiWuIce::update_stresses, tsai_wu_associated_multiplier
// with SimdLanes), while elastic points in between are finished at once.
// Reference: the one-point return tsai_wu_associated_return() applied here
// point by point. A batch of 1 000 points at temperatures from -1 to -16 °C
// (each with its own coefficients), elastic and plastic in random order,
// trial states from barely outside to far outside the surface: stress and plastic strain agree to 1e-12 of the stress
// scale, equivalent plastic strain likewise, and the elastic points keep
// their trial stress (to round-off). The states are compressive, so the tensile
// cut-off does not act.

#include <ice_impact/material/tsai_wu_ice.h>
#include <ice_impact/material/tsai_wu_return_mapping.h>

#include <cmath>
#include <random>

#include "tests.h"

using namespace IceImpact;
using namespace IceImpact::Material;
using dealii::SymmetricTensor;
using testing::check;
using testing::fmt;

int
main()
{
  dealii::ParameterHandler prm;
  TsaiWuIce::declare_parameters(prm);
  TsaiWuIce ice;
  ice.parse_parameters(prm);
  const double K = ice.elastic_constants().bulk_modulus, G = ice.elastic_constants().shear_modulus;

  constexpr unsigned int             n = 1000;
  std::mt19937                       rng(7);
  std::uniform_real_distribution<>   unit(0., 1.);
  std::vector<PointState>            states(n);
  std::vector<SymmetricTensor<2, 3>> increments(n);
  std::vector<double>                rows(n * ice.history_names().size());
  const HistoryView                  history{rows.data(), static_cast<unsigned int>(ice.history_names().size())};
  unsigned int                       n_plastic = 0;
  for (unsigned int q = 0; q < n; ++q)
    {
      states[q].temperature = -1. - 15. * unit(rng);
      ice.initialize_point(states[q], history[q]);
      // Compression of 1-20 MPa with a deviator, then a strain increment
      // that stays inside (elastic) or leaves the surface by a factor of
      // 1.001 to 100 in strain.
      for (unsigned int d = 0; d < 3; ++d)
        states[q].stress[d][d] = -1e6 - 19e6 * unit(rng);
      states[q].stress[0][1] = 2e6 * (unit(rng) - 0.5);
      const bool   plastic   = unit(rng) < 0.5;
      const double magnitude = plastic ? 1e-3 * std::pow(10., 2. * unit(rng)) : 1e-7;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          increments[q][i][j] = magnitude * (unit(rng) - 0.5 - (i == j ? 0.3 : 0.));
    }

  // The reference, point by point, on copies.
  std::vector<PointState> expected = states;
  double                  scale    = 0;
  bool                    compressive = true;
  for (unsigned int q = 0; q < n; ++q)
    {
      const SymmetricTensor<2, 3> trial =
        ice.elastic_constants().elastic_predictor(expected[q].stress, increments[q]);
      const TsaiWuReturn r = tsai_wu_associated_return(trial, TsaiWuIce::coefficients_of(history[q]), K, G);
      n_plastic += r.plastic;
      expected[q].stress = r.stress;
      if (r.plastic)
        {
          expected[q].plastic_strain += r.plastic_strain_increment;
          expected[q].equivalent_plastic_strain +=
            std::sqrt(2. / 3. * (r.plastic_strain_increment * r.plastic_strain_increment));
        }
      scale = std::max(scale, r.stress.norm());
      compressive = compressive && -dealii::trace(r.stress) / 3. > 0;
    }

  ice.update_stresses(dealii::make_array_view(increments), dealii::make_array_view(states), history);

  double stress_error = 0, strain_error = 0, equivalent_error = 0, strain_scale = 0;
  double elastic_error = 0;
  for (unsigned int q = 0; q < n; ++q)
    {
      stress_error = std::max(stress_error, (states[q].stress - expected[q].stress).norm());
      strain_error = std::max(strain_error, (states[q].plastic_strain - expected[q].plastic_strain).norm());
      strain_scale = std::max(strain_scale, expected[q].plastic_strain.norm());
      equivalent_error = std::max(equivalent_error, std::abs(states[q].equivalent_plastic_strain -
                                                             expected[q].equivalent_plastic_strain));
      if (expected[q].equivalent_plastic_strain == 0)
        elastic_error = std::max(elastic_error, (states[q].stress - expected[q].stress).norm() +
                                                  states[q].equivalent_plastic_strain * scale);
    }
  check(compressive, "every point ends in compression");
  check(n_plastic > 300 && n_plastic < 700,
        "elastic and plastic points mixed (" + std::to_string(n_plastic) + " of " + std::to_string(n) +
          " plastic)");
  check(stress_error <= 1e-12 * scale, "stress as the one-point return to 1e-12 of its scale");
  check(strain_error <= 1e-12 * strain_scale && equivalent_error <= 1e-12 * strain_scale,
        "plastic strain and equivalent plastic strain as the one-point return to 1e-12");
  // Not bitwise: the library is compiled for this CPU (fused multiply-adds),
  // the reference in this test is not.
  check(elastic_error <= 1e-14 * scale, "elastic points keep their trial stress (1e-14 of the scale)");
  return testing::finish();
}
