// 'Failure/Tensile failure = pressure cap' (doc/ice_model.md): the pressure
// is limited at p >= p_cutoff (-2 MPa default), the shear bounded by the
// Tsai-Wu surface (paper Eq. 1) at that pressure, no erosion by tension.
// References, by hand from the elastic constants and paper Table 1:
//   - hydrostatic tension in steps tr(Δε) = 1e-4: p = -K tr(ε) until the
//     cut-off, then p = p_cutoff = -2 MPa exactly, the excess tr(ε) - 2e6/K
//     plastic (opening) strain; the driver flags no failure, the stress stays
//     finite; with the default 'erode' the same path fails in tension at the
//     third step (p = -2.375 MPa);
//   - a trial state p_tr = -8 MPa with shear sqrt(J2_tr) = 1.5 sqrt(J2_cap)
//     ends at p = p_cutoff with J2 = J2_allow(p_cutoff) = a0 + a1 p + a2 p²:
//     18.60 MPa² at -1 °C, 53.79 MPa² at -16 °C, for both flow rules; a small
//     shear (1 MPa) at the same trial pressure is left elastic (s = s_tr);
//   - the compressive criterion of paper Eq. 2 still fires: unconfined
//     compression at -1 °C erodes by plastic strain once
//     ε_eq > ε_f(σ_c/3) = 0.01 + (σ_c/3 / 1e8 - 0.6)² = 0.3337.

#include <ice_impact/material/tsai_wu_ice.h>
#include <ice_impact/material_point/driver.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using namespace IceImpact::Material;
using namespace IceImpact::MaterialPoint;
using dealii::SymmetricTensor;
using testing::check;
using testing::fmt;

namespace
{
  std::unique_ptr<TsaiWuIce>
  make_ice(const std::string &tensile_failure, const std::string &flow_rule = "associated")
  {
    dealii::ParameterHandler prm;
    TsaiWuIce::declare_parameters(prm);
    prm.set("Flow rule", flow_rule);
    prm.enter_subsection("Failure");
    prm.set("Tensile failure", tensile_failure);
    prm.leave_subsection();
    auto ice = std::make_unique<TsaiWuIce>();
    ice->parse_parameters(prm);
    return ice;
  }

  PathSegment
  hydrostatic(const double volumetric_strain, const unsigned int steps)
  {
    PathSegment s{};
    s.control.fill(Control::strain);
    for (unsigned int d = 0; d < 3; ++d)
      s.increment[d] = volumetric_strain / 3.;
    s.n_steps = steps;
    return s;
  }

  PathSegment
  unconfined(const double axial_strain, const unsigned int steps)
  {
    PathSegment s{};
    s.control.fill(Control::stress);
    s.control[0]   = Control::strain;
    s.increment[0] = axial_strain;
    s.n_steps      = steps;
    return s;
  }

  bool
  finite(const SymmetricTensor<2, 3> &t)
  {
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        if (!std::isfinite(t[i][j]))
          return false;
    return true;
  }
} // namespace

int
main()
{
  const double E = 9.5e9, nu = 0.3;
  const double K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  const double p_cutoff = -2e6;

  // Table 1 rows -1 and -16 °C in MPa units, typed here independently.
  const double T[]  = {-1, -16};
  const double a0[] = {22.794, 65.921};
  const double a1[] = {2.051, 5.932};
  const double a2[] = {-0.02279, -0.06592};

  // 1. Hydrostatic tension.
  for (const std::string flow : {"associated", "non-dilatant"})
    {
      const auto   ice = make_ice("pressure cap", flow);
      const Driver driver(*ice);
      PointState   initial;
      initial.temperature = -1;
      const auto records  = driver.run({hydrostatic(3e-3, 30)}, initial);
      bool       follows = records.size() == 31, no_failure = true, all_finite = true;
      for (const auto &r : records)
        {
          const double tr = dealii::trace(r.strain);
          const double p  = std::max(-K * tr, p_cutoff);
          follows = follows && std::abs(pressure(r.state.stress) - p) <= 1e-12 * std::abs(p_cutoff) &&
                    std::abs(dealii::trace(r.state.plastic_strain) - std::max(0., tr + p_cutoff / K)) <=
                      1e-12 * tr;
          no_failure = no_failure && r.failure == FailureMode::none && !r.state.failed &&
                       !TsaiWuIce::is_cracked(r.history.data());
          all_finite = all_finite && finite(r.state.stress);
        }
      check(follows, flow + ": hydrostatic tension to tr(eps) = 3e-3: p = max(-K tr(eps), -2 MPa), "
                            "plastic opening tr(eps) - 2e6/K = " +
                       fmt(3e-3 - 2e6 / K, 4) + " at the end");
      check(no_failure && all_finite, flow + ": no failure flagged in 30 steps, stress finite");
    }
  {
    const auto   eroding = make_ice("erode");
    const Driver driver(*eroding);
    PointState   initial;
    initial.temperature = -1;
    const auto records  = driver.run({hydrostatic(3e-3, 30)}, initial);
    check(records.size() == 4 && records.back().failure == FailureMode::tension,
          "default 'erode': the same path fails in tension at step " +
            std::to_string(records.back().step) + " (p = " +
            fmt(pressure(records.back().state.stress) / 1e6, 4) + " MPa)");
  }

  // 2. Tension with shear.
  for (unsigned int i = 0; i < 2; ++i)
    {
      const double pm     = p_cutoff / 1e6;
      const double J2_cap = (a0[i] + a1[i] * pm + a2[i] * pm * pm) * 1e12;
      const double p_tr   = -8e6;
      for (const std::string flow : {"associated", "non-dilatant"})
        {
          const auto ice = make_ice("pressure cap", flow);
          for (const double tau : {1.5 * std::sqrt(J2_cap), 1e6})
            {
              PointState          state;
              std::vector<double> history(ice->history_names().size());
              state.temperature = T[i];
              ice->initialize_point(state, history.data());
              SymmetricTensor<2, 3> increment = (-p_tr / K / 3.) * dealii::unit_symmetric_tensor<3>();
              increment[0][1] = tau / (2. * G);
              ice->update_stress(increment, state, history.data());
              const double p  = pressure(state.stress);
              const double J2 = second_deviatoric_invariant(state.stress);
              const std::string what = "T = " + fmt(T[i]) + ", " + flow + ", p_tr = -8 MPa, sqrt(J2_tr) = " +
                                       fmt(tau / 1e6, 4) + " MPa: ";
              if (tau > 1e6)
                check(testing::relatively_close(p, p_cutoff, 1e-12) &&
                        testing::relatively_close(J2, J2_cap, 1e-10) && finite(state.stress),
                      what + "p = -2 MPa, J2 = J2_allow(p_cutoff) = " + fmt(J2 / 1e12, 6) +
                        " MPa^2 (Table 1: " + fmt(J2_cap / 1e12, 6) + ")");
              else
                check(testing::relatively_close(p, p_cutoff, 1e-12) &&
                        testing::relatively_close(J2, tau * tau, 1e-12),
                      what + "p = -2 MPa, shear left elastic (J2 = J2_tr)");
              // The volumetric plastic strain is the opening (p_cutoff - p_tr)/K.
              check(testing::relatively_close(dealii::trace(state.plastic_strain),
                                              (p_cutoff - p_tr) / K, 1e-10),
                    what + "opening strain tr(eps_p) = (p_cutoff - p_tr)/K = " +
                      fmt((p_cutoff - p_tr) / K, 4));
            }
        }
    }
  {
    // Shear large enough that the associated return alone lifts p above the
    // cut-off: the cap stays inactive and the state is on f = 0.
    const auto ice = make_ice("pressure cap");
    PointState          state;
    std::vector<double> history(ice->history_names().size());
    state.temperature = -16;
    ice->initialize_point(state, history.data());
    SymmetricTensor<2, 3> increment = (8e6 / K / 3.) * dealii::unit_symmetric_tensor<3>();
    increment[0][1] = 16e6 / (2. * G);
    ice->update_stress(increment, state, history.data());
    const double p  = pressure(state.stress) / 1e6;
    const double J2 = second_deviatoric_invariant(state.stress) / 1e12;
    check(p > -2 && std::abs(J2 - (a0[1] + a1[1] * p + a2[1] * p * p)) <= 1e-8 * a0[1],
          "T = -16, associated, p_tr = -8 MPa, sqrt(J2_tr) = 16 MPa: the return itself ends at p = " +
            fmt(p, 4) + " MPa > p_cutoff, on f = 0, cap inactive");
  }

  // 3. The compressive criterion still erodes.
  {
    const auto ice = make_ice("pressure cap");
    check(ice->failure_mode(-5e6, 0.) == FailureMode::none &&
            ice->failure_mode(-5e6, 0.44) == FailureMode::plastic_strain,
          "mean p = -5 MPa: no tensile failure; eps_eq = 0.44 > eps_f(-5 MPa) = " +
            fmt(0.01 + std::pow(-0.05 - 0.6, 2), 4) + " fails by plastic strain");
    const Driver driver(*ice);
    PointState   initial;
    initial.temperature = -1;
    const auto   records = driver.run({unconfined(-0.5, 500)}, initial);
    const auto & last    = records.back();
    const auto & before  = records[records.size() - 2];
    const double A       = 1. / 3. - a2[0] / 9.;
    const double sigma_c = (a1[0] / 3. + std::sqrt(a1[0] * a1[0] / 9. + 4. * a0[0] * A)) / (2. * A);
    const double eps_f   = 0.01 + std::pow(sigma_c / 3. / 100. - 0.6, 2);
    check(last.failure == FailureMode::plastic_strain && records.size() < 501,
          "unconfined compression at -1 C fails by plastic strain at step " +
            std::to_string(last.step) + " (axial strain " + fmt(-last.strain[0][0], 3) + ")");
    check(before.state.equivalent_plastic_strain <= eps_f &&
            last.state.equivalent_plastic_strain > eps_f &&
            testing::relatively_close(pressure(last.state.stress) / 1e6, sigma_c / 3., 1e-6),
          "... the step where eps_eq passes eps_f(sigma_c/3 = " + fmt(sigma_c / 3., 5) +
            " MPa) = " + fmt(eps_f, 4));
  }
  return testing::finish();
}
