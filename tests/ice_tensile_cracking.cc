// 'Tensile failure = pressure only': ice that meets the cut-off pressure
// cracks instead of eroding and carries hydrostatic compression only.
// References, by hand from the elastic constants (K = E / (3(1 - 2ν))):
//   - hydrostatic tension: the stress follows -K tr(ε) I until p < p_cutoff,
//     then drops to zero (cracked, not failed);
//   - closing the crack by a volumetric strain -e gives p = K e exactly, with
//     no deviatoric stress; opening it again gives p = 0, never tension;
//   - a pure shear strain γ on the cracked point leaves σ = -p I and adds
//     sqrt(2/3) |dev Δε| to ε_eq (all of it plastic flow);
//   - with the default 'erode', the same tension leaves the point uncracked
//     (the element is eroded by the solver instead).

#include <ice_impact/material/tsai_wu_ice.h>

#include "tests.h"

using namespace IceImpact;
using namespace IceImpact::Material;
using dealii::SymmetricTensor;
using testing::check;
using testing::fmt;

namespace
{
  std::unique_ptr<TsaiWuIce>
  make_ice(const std::string &tensile_failure)
  {
    dealii::ParameterHandler prm;
    TsaiWuIce::declare_parameters(prm);
    prm.enter_subsection("Failure");
    prm.set("Tensile failure", tensile_failure);
    prm.leave_subsection();
    auto ice = std::make_unique<TsaiWuIce>();
    ice->parse_parameters(prm);
    return ice;
  }

  void
  step(const TsaiWuIce &           ice,
       PointState &                state,
       std::vector<double> &       history,
       const SymmetricTensor<2, 3> &increment)
  {
    const SymmetricTensor<2, 3> increments[1] = {increment};
    ice.update_stresses(dealii::make_array_view(increments, increments + 1),
                        dealii::make_array_view(&state, &state + 1),
                        Material::HistoryView{history.data(), 1});
  }

  SymmetricTensor<2, 3>
  volumetric(const double e) // tr = e
  {
    return (e / 3.) * dealii::unit_symmetric_tensor<3>();
  }
} // namespace

int
main()
{
  const double E = 9.5e9, nu = 0.3, K = E / (3 * (1 - 2 * nu));

  const auto ice = make_ice("pressure only");
  PointState          state;
  std::vector<double> history(ice->history_names().size());
  state.temperature = -1;
  ice->initialize_point(state, history.data());

  // Hydrostatic tension in steps of 1e-4 volumetric strain (Δp = -0.79 MPa).
  double       p_before = 0;
  unsigned int steps    = 0;
  while (!TsaiWuIce::is_cracked(history.data()) && steps < 100)
    {
      p_before = pressure(state.stress);
      step(*ice, state, history, volumetric(1e-4));
      ++steps;
    }
  check(TsaiWuIce::is_cracked(history.data()) && !state.failed && steps == 3,
        "hydrostatic tension cracks the point at the third step (p would be " +
          fmt(-3e-4 * K / 1e6, 4) + " MPa < -2 MPa), without eroding it");
  check(testing::relatively_close(p_before, -2e-4 * K, 1e-10),
        "before cracking p = -K tr(eps) = " + fmt(-2e-4 * K / 1e6, 4) + " MPa");
  check(state.stress.norm() == 0, "cracking releases the stress at once");

  step(*ice, state, history, volumetric(-2e-4));
  check(testing::relatively_close(pressure(state.stress), 2e-4 * K, 1e-12) &&
          dealii::deviator(state.stress).norm() <= 1e-12 * state.stress.norm(),
        "closing the crack by tr(eps) = -2e-4: p = K 2e-4 = " + fmt(2e-4 * K / 1e6, 4) +
          " MPa, no deviatoric stress");

  const double          p_closed = pressure(state.stress);
  const double          eps_eq0  = state.equivalent_plastic_strain;
  SymmetricTensor<2, 3> shear;
  shear[0][1] = 1e-3; // engineering shear 2e-3
  for (unsigned int k = 0; k < 10; ++k)
    step(*ice, state, history, shear);
  check(testing::relatively_close(pressure(state.stress), p_closed, 1e-12) &&
          dealii::deviator(state.stress).norm() <= 1e-12 * state.stress.norm(),
        "pure shear on the cracked point: stress stays -p I");
  check(testing::relatively_close(state.equivalent_plastic_strain - eps_eq0,
                                  10 * std::sqrt(2. / 3. * 2e-6), 1e-12),
        "pure shear adds sqrt(2/3 dev:dev) per step to eps_eq (" +
          fmt(10 * std::sqrt(2. / 3. * 2e-6), 4) + ")");

  step(*ice, state, history, volumetric(5e-4));
  check(state.stress.norm() == 0, "opening the crack again: p = 0, no tension");

  const auto eroding = make_ice("erode");
  PointState          intact;
  std::vector<double> intact_history(eroding->history_names().size());
  intact.temperature = -1;
  eroding->initialize_point(intact, intact_history.data());
  for (unsigned int k = 0; k < 3; ++k)
    step(*eroding, intact, intact_history, volumetric(1e-4));
  check(!TsaiWuIce::is_cracked(intact_history.data()) && pressure(intact.stress) < -2e6,
        "default 'erode': the point keeps its tension (p = " +
          fmt(pressure(intact.stress) / 1e6, 4) + " MPa) for the solver to erode it");
  return testing::finish();
}
