// Failure criterion of paper Eq. (2): ε_f = ε0 + (p/p_ref - 0.6)² checked by
// hand at sample pressures, the tensile cut-off, custom parameters, and the
// driver: confined compression fails exactly when ε_eq first exceeds ε_f(p),
// uniaxial-strain tension fails when p first drops below p_cutoff.

#include <ice_impact/material/ice_failure_criterion.h>
#include <ice_impact/material/tsai_wu_ice.h>
#include <ice_impact/material_point/driver.h>

#include "tests.h"

using namespace IceImpact;
using namespace IceImpact::Material;
using testing::check;
using testing::fmt;

int
main()
{
  IceFailureCriterion criterion; // defaults: ε0 0.01, p_ref 1e8, 0.6, -2 MPa
  // Hand calculation: ε_f(p) = 0.01 + (p/1e8 - 0.6)².
  const std::vector<std::pair<double, double>> hand = {
    {0., 0.37}, {30e6, 0.10}, {60e6, 0.01}, {100e6, 0.17}, {-1e6, 0.3821}};
  for (const auto &[p, eps] : hand)
    check(testing::relatively_close(criterion.failure_strain(p), eps, 1e-12),
          "eps_f(" + fmt(p / 1e6) + " MPa) = " + fmt(criterion.failure_strain(p), 6) +
            " (hand " + fmt(eps, 6) + ")");

  check(criterion.evaluate(-2.1e6, 0.) == FailureMode::tension, "p = -2.1 MPa: tensile failure");
  check(criterion.evaluate(-1.9e6, 0.) == FailureMode::none, "p = -1.9 MPa: intact");
  check(criterion.evaluate(60e6, 0.0101) == FailureMode::plastic_strain,
        "p = 60 MPa, eps = 0.0101 > 0.01: strain failure");
  check(criterion.evaluate(60e6, 0.0099) == FailureMode::none, "p = 60 MPa, eps = 0.0099: intact");
  check(criterion.evaluate(30e6, 0.0999) == FailureMode::none &&
          criterion.evaluate(30e6, 0.1001) == FailureMode::plastic_strain,
        "p = 30 MPa: threshold at 0.10");

  // Parameters: ε0 = 0.02, shift 0.5, p_ref 50 MPa, cut-off -1 MPa.
  {
    dealii::ParameterHandler prm;
    IceFailureCriterion::declare_parameters(prm);
    prm.enter_subsection("Failure");
    prm.set("Initial failure strain", 0.02);
    prm.set("Pressure shift", 0.5);
    prm.set("Reference pressure", 5e7);
    prm.set("Cut-off pressure", -1e6);
    prm.leave_subsection();
    IceFailureCriterion custom;
    custom.parse_parameters(prm);
    check(testing::relatively_close(custom.failure_strain(40e6), 0.02 + 0.3 * 0.3, 1e-12),
          "custom eps_f(40 MPa) = 0.02 + (0.8 - 0.5)^2");
    check(custom.evaluate(-1.1e6, 0) == FailureMode::tension, "custom cut-off -1 MPa");
  }

  // Through the driver (the point stands for an element's means).
  dealii::ParameterHandler prm;
  TsaiWuIce::declare_parameters(prm);
  TsaiWuIce ice;
  ice.parse_parameters(prm);
  const MaterialPoint::Driver driver(ice);
  PointState                  initial;
  initial.temperature = -1;

  {
    MaterialPoint::PathSegment confined{};
    confined.control.fill(MaterialPoint::Control::strain);
    confined.increment[0] = -0.4;
    confined.n_steps      = 4000;
    const auto records    = driver.run({confined}, initial);
    const auto &last      = records.back();
    const auto &before    = records[records.size() - 2];
    check(last.failure == FailureMode::plastic_strain, "confined compression fails by plastic strain");
    const double p_last = pressure(last.state.stress), p_before = pressure(before.state.stress);
    check(last.state.equivalent_plastic_strain > criterion.failure_strain(p_last) &&
            before.state.equivalent_plastic_strain <= criterion.failure_strain(p_before),
          "fails at the first step with eps_eq > eps_f(p): eps_eq = " +
            fmt(last.state.equivalent_plastic_strain, 4) + ", eps_f = " +
            fmt(criterion.failure_strain(p_last), 4) + " at p = " + fmt(p_last / 1e6, 4) + " MPa");
  }
  {
    MaterialPoint::PathSegment tension{};
    tension.control.fill(MaterialPoint::Control::strain);
    tension.increment[0] = 0.01;
    tension.n_steps      = 2000;
    const auto records   = driver.run({tension}, initial);
    const auto &last     = records.back();
    const auto &before   = records[records.size() - 2];
    check(last.failure == FailureMode::tension &&
            pressure(last.state.stress) < -2e6 && pressure(before.state.stress) >= -2e6,
          "uniaxial-strain tension fails when p first drops below -2 MPa (p = " +
            fmt(pressure(last.state.stress) / 1e6, 4) + " MPa)");
  }
  return testing::finish();
}
