// Cost of one stress update at a material point, for the ice and steel
// models, elastic and plastic: ns per update through the batched interface
// the solver uses. A collision run needs of the order of 1e9 updates.
//
//   cmake --build build --target material-point-benchmark
//   build/bench/material-point-benchmark [points] [sweeps]

#include <ice_impact/material/j2_steel.h>
#include <ice_impact/material/tsai_wu_ice.h>
#include <ice_impact/material/tsai_wu_return_mapping.h>

#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <random>
#include <vector>

using namespace IceImpact::Material;
using dealii::SymmetricTensor;

namespace
{
  using Clock = std::chrono::steady_clock;

  // ns per point for updating @p base (with history rows @p base_history,
  // history_names().size() values each) + @p increments @p sweeps times.
  // Each sweep starts from a fresh copy of the base (outside the timed
  // region) so every update sees the same kind of trial state.
  double
  time_updates(const Interface &                         model,
               const std::vector<PointState> &           base,
               const std::vector<double> &               base_history,
               const std::vector<SymmetricTensor<2, 3>> &increments,
               const unsigned int                        sweeps,
               double &                                  checksum)
  {
    std::vector<PointState> work(base);
    std::vector<double>     work_history(base_history);
    const unsigned int      stride   = model.history_names().size();
    double                  total_ns = 0;
    for (unsigned int s = 0; s < sweeps; ++s)
      {
        std::copy(base.begin(), base.end(), work.begin());
        std::copy(base_history.begin(), base_history.end(), work_history.begin());
        const auto t1 = Clock::now();
        model.update_stresses(dealii::make_array_view(increments), dealii::make_array_view(work),
                              HistoryView{work_history.data(), stride});
        const auto t2 = Clock::now();
        total_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
        checksum += work[s % work.size()].stress[0][0];
      }
    return total_ns / (double(sweeps) * base.size());
  }

  SymmetricTensor<2, 3>
  random_direction(std::mt19937 &rng)
  {
    std::uniform_real_distribution<double> u(-1, 1);
    SymmetricTensor<2, 3>                  t;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        t[i][j] = u(rng);
    return t / t.norm();
  }
} // namespace

int
main(int argc, char **argv)
{
  const unsigned int n_points = argc > 1 ? std::atoi(argv[1]) : 32768;
  const unsigned int sweeps   = argc > 2 ? std::atoi(argv[2]) : 100;
  std::mt19937       rng(1);
  double             checksum = 0;

  dealii::ParameterHandler ice_prm;
  TsaiWuIce::declare_parameters(ice_prm);
  TsaiWuIce ice;
  ice.parse_parameters(ice_prm);
  dealii::ParameterHandler steel_prm;
  J2Steel::declare_parameters(steel_prm);
  J2Steel steel;
  steel.parse_parameters(steel_prm);

  std::cout << "Material-point benchmark: " << n_points << " points x " << sweeps
            << " sweeps, batched update_stresses()\n\n";
  std::cout << std::left << std::setw(28) << "case" << std::right << std::setw(14)
            << "ns/update" << std::setw(22) << "s per 1e9 updates" << '\n';
  const auto report = [](const std::string &name, const double ns) {
    std::cout << std::left << std::setw(28) << name << std::right << std::setw(14) << std::fixed
              << std::setprecision(1) << ns << std::setw(22) << std::setprecision(0) << ns
              << '\n';
  };

  // Ice: temperatures across Table 1; elastic states well inside the
  // surface with tiny increments; plastic states on the surface pushed
  // outwards along a random direction (trial f > 0).
  {
    std::uniform_real_distribution<double> temperature(-16, -1);
    std::vector<PointState>                elastic_states(n_points), plastic_states(n_points);
    std::vector<SymmetricTensor<2, 3>>     small(n_points), outward(n_points);
    const unsigned int                     stride = ice.history_names().size();
    std::vector<double>                    history(n_points * stride);
    unsigned int                           iterations = 0, plastic = 0;
    for (unsigned int q = 0; q < n_points; ++q)
      {
        PointState    s;
        double *const row = &history[q * stride];
        s.temperature     = temperature(rng);
        ice.initialize_point(s, row);
        const TsaiWuCoefficients c = TsaiWuIce::coefficients_of(row);
        s.stress                   = 1e6 * random_direction(rng); // |σ| = 1 MPa: elastic
        elastic_states[q]          = s;
        small[q]                   = 1e-7 * random_direction(rng);

        // Project a random 30 MPa state onto the surface, then load outwards.
        const TsaiWuReturn on = tsai_wu_return_mapping(3e7 * random_direction(rng), c,
                                                       ice.elastic_constants().bulk_modulus,
                                                       ice.elastic_constants().shear_modulus);
        s.stress              = on.stress;
        plastic_states[q]     = s;
        outward[q]            = 2e-5 * on.plastic_strain_increment / on.plastic_strain_increment.norm();
        const SymmetricTensor<2, 3> trial =
          ice.elastic_constants().elastic_predictor(s.stress, outward[q]);
        const TsaiWuReturn r = tsai_wu_return_mapping(trial, c, ice.elastic_constants().bulk_modulus,
                                                      ice.elastic_constants().shear_modulus);
        iterations += r.iterations;
        plastic += r.plastic;
      }
    report("ice elastic", time_updates(ice, elastic_states, history, small, sweeps, checksum));
    report("ice plastic", time_updates(ice, plastic_states, history, outward, sweeps, checksum));
    std::cout << "  (plastic: " << plastic << " of " << n_points
              << " trial states outside, mean Newton iterations " << std::setprecision(2)
              << double(iterations) / std::max(1u, plastic) << ")\n";
  }

  // Steel: elastic below 285 MPa; plastic on the hardening surface.
  {
    std::vector<PointState>            elastic_states(n_points), plastic_states(n_points);
    std::vector<SymmetricTensor<2, 3>> small(n_points), outward(n_points);
    for (unsigned int q = 0; q < n_points; ++q)
      {
        PointState s;
        s.stress          = 5e7 * dealii::deviator(random_direction(rng));
        elastic_states[q] = s;
        small[q]          = 1e-7 * random_direction(rng);
        const SymmetricTensor<2, 3> n = dealii::deviator(random_direction(rng));
        s.stress                        = 285e6 * n / std::sqrt(1.5 * (n * n));
        plastic_states[q]               = s;
        outward[q]                      = 1e-4 * n / n.norm();
      }
    // Steel has no history.
    report("steel elastic", time_updates(steel, elastic_states, {}, small, sweeps, checksum));
    report("steel plastic", time_updates(steel, plastic_states, {}, outward, sweeps, checksum));
  }
  std::cout << "\n(checksum " << std::setprecision(3) << std::scientific << checksum << ")\n";
  return 0;
}
