// The J2 radial return computed one point per SIMD lane (doc/steel_model.md,
// "Computed in lanes"): 8 groups of points updated in one call of
// update_stresses (full lane groups and a remainder) against each point
// updated alone, and against the conditions the return must meet whatever
// the code: a plastic point ends on the yield surface of the hardening
// table, σ_eq = σ_y(ε_eq) with the table interpolated here independently;
// its plastic strain increment is Δγ (3/2) s / σ_eq (the normality of the
// flow, with s the deviator of the returned stress); the pressure is the
// elastic one, p_n - K tr Δε. Points elastic, plastic on the first
// segment, crossing segments in one step, beyond the last row, and failed
// points are mixed in every lane group; the table has four rows.

#include <ice_impact/material/j2_steel.h>

#include <cmath>
#include <random>

#include "tests.h"

using namespace IceImpact;
using namespace IceImpact::Material;
using testing::check;

namespace
{
  const std::vector<std::pair<double, double>> rows = {{0, 285e6}, {0.02, 330e6}, {0.05, 370e6}, {0.15, 420e6}};

  double
  table_stress(const double e)
  {
    unsigned int k = 0;
    while (k + 2 < rows.size() && e > rows[k + 1].first)
      ++k;
    const double slope = (rows[k + 1].second - rows[k].second) / (rows[k + 1].first - rows[k].first);
    return rows[k].second + slope * (e - rows[k].first);
  }

  double
  von_mises(const SymmetricTensor<2, 3> &s)
  {
    return std::sqrt(3. * second_deviatoric_invariant(s));
  }
} // namespace

int
main()
{
  dealii::ParameterHandler prm;
  J2Steel::declare_parameters(prm);
  std::string table;
  for (const auto &[e, s] : rows)
    table += (table.empty() ? "" : "; ") + std::to_string(e) + ", " + std::to_string(s);
  prm.set("Hardening table", table);
  J2Steel steel;
  steel.parse_parameters(prm);
  const double K = steel.elastic_constants().bulk_modulus;

  std::mt19937                           random(7);
  std::uniform_real_distribution<double> unit(-1., 1.);
  const unsigned int                     n = 8 * 8 + 5; // full lane groups on any machine, and a remainder
  std::vector<SymmetricTensor<2, 3>>     increments(n);
  std::vector<PointState>                states(n);
  unsigned int                           counts[4] = {}; // elastic, plastic, across a row, failed
  for (unsigned int q = 0; q < n; ++q)
    {
      // Plastic strains on every segment, some just before a row, and
      // beyond the last; stresses from inside to far outside the surface,
      // increments up to 1 %.
      const double eq_strains[7]   = {0, 0.015, 0.045, 0.03, 0.14, 0.2, 0.0199};
      PointState & s               = states[q];
      s.equivalent_plastic_strain = eq_strains[q % 7];
      const double size            = (q % 3) * 0.6 * table_stress(s.equivalent_plastic_strain);
      for (unsigned int k = 0; k < 6; ++k)
        {
          s.stress.access_raw_entry(k)         = size * unit(random) / 2;
          s.plastic_strain.access_raw_entry(k) = 0.01 * unit(random);
          increments[q].access_raw_entry(k)    = (q % 5) * 2.5e-3 * unit(random);
        }
      s.failed = q % 11 == 10;
    }

  std::vector<PointState> together = states, alone = states;
  steel.update_stresses(dealii::make_array_view(increments), dealii::make_array_view(together), {nullptr, 0});
  double worst_alone = 0, worst_surface = 0, worst_flow = 0, worst_pressure = 0;
  for (unsigned int q = 0; q < n; ++q)
    {
      steel.update_stress(increments[q], alone[q], nullptr);
      const PointState &before = states[q], &after = together[q];
      const double      scale  = table_stress(after.equivalent_plastic_strain);
      worst_alone              = std::max({worst_alone, (after.stress - alone[q].stress).norm() / scale,
                                           (after.plastic_strain - alone[q].plastic_strain).norm(),
                                           std::abs(after.equivalent_plastic_strain - alone[q].equivalent_plastic_strain)});
      if (before.failed)
        {
          ++counts[3];
          worst_surface = std::max(worst_surface, after.stress.norm());
          continue;
        }
      const double dgamma = after.equivalent_plastic_strain - before.equivalent_plastic_strain;
      worst_pressure =
        std::max(worst_pressure,
                 std::abs(pressure(after.stress) - (pressure(before.stress) - K * dealii::trace(increments[q]))) / scale);
      if (dgamma == 0)
        {
          ++counts[0];
          worst_surface = std::max(worst_surface, std::max(0., von_mises(after.stress) - scale) / scale);
          continue;
        }
      ++counts[1];
      const auto segment = [](const double e) {
        unsigned int k = 0;
        while (k + 2 < rows.size() && e > rows[k + 1].first)
          ++k;
        return k;
      };
      counts[2] += segment(after.equivalent_plastic_strain) != segment(before.equivalent_plastic_strain);
      const double q_eq = von_mises(after.stress);
      worst_surface     = std::max(worst_surface, std::abs(q_eq - scale) / scale);
      const SymmetricTensor<2, 3> flow = (1.5 * dgamma / q_eq) * dealii::deviator(after.stress);
      worst_flow = std::max(worst_flow, (after.plastic_strain - before.plastic_strain - flow).norm() / dgamma);
    }
  testing::log() << n << " points: " << counts[0] << " elastic, " << counts[1] << " plastic (" << counts[2]
                 << " crossing a row of the table), " << counts[3] << " failed\n";
  check(counts[0] > 5 && counts[1] > 20 && counts[2] > 5 && counts[3] > 3, "every kind of point is there");
  check(worst_alone < 1e-14, "in lanes as one point at a time, to 1e-14 (the same arithmetic but for fused multiply-adds)");
  check(worst_surface < 1e-12, "plastic points on sigma_y(eps_eq) of the table, elastic ones inside, failed ones free");
  check(worst_flow < 1e-12, "the plastic strain increment is normal to the surface");
  check(worst_pressure < 1e-12, "the pressure is the elastic one");
  return testing::finish();
}
