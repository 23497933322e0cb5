// The element kernel's energy account learns of a crack from the model's
// history (Material::Interface::stress_release_flag(), doc/formulation.md,
// "Energy account"): ice that cracks under 'Tensile failure = pressure
// only' releases its stress without plastic strain, and the element's whole
// stored energy counts as dissipated in that step.
//
// The 2x2x2 patch of Tsai-Wu ice (-1 °C, small strain, no bulk viscosity)
// in homogeneous hydrostatic tension, tr Δε = 1e-4 per step (Δp =
// -0.79 MPa, K = E / (3(1 - 2ν))), cracks at the third step (p would be
// -2.4 MPa < -2 MPa, test ice_tensile_cracking). References by hand, per
// element of volume V:
//   - steps 1 and 2 are elastic: plastic energy exactly 0, internal energy
//     ½ K (2e-4)² V;
//   - the third step adds the trapezoidal work ½ K 2e-4 · 1e-4 V of the
//     stress released to 0, and the crack dissipates the total: plastic =
//     internal = K (½ (2e-4)² + ½ 2e-4 · 1e-4) V;
//   - the open crack carries no stress, so a fourth step changes nothing.

#include <ice_impact/material/tsai_wu_ice.h>
#include <ice_impact/solver/element_kernel.h>

#include <cmath>

#include "patch_mesh.h"
#include "tests.h"

using namespace IceImpact;
using namespace IceImpact::Solver;
using testing::check;
using testing::fmt;

int
main()
{
  dealii::ParameterHandler prm;
  Material::TsaiWuIce::declare_parameters(prm);
  prm.enter_subsection("Failure");
  prm.set("Tensile failure", "pressure only");
  prm.leave_subsection();
  Material::TsaiWuIce ice;
  ice.parse_parameters(prm);
  const double E = 9.5e9, nu = 0.3, K = E / (3 * (1 - 2 * nu)), step_strain = 1e-4;

  testing::PatchMesh patch(0.);
  ElementArrays &    elements = patch.elements;
  elements.history_stride     = ice.history_names().size();
  elements.resize(elements.size());
  for (unsigned int e = 0; e < elements.size(); ++e)
    {
      elements.states[e].temperature = -1;
      ice.initialize_point(elements.states[e], elements.history_row(e));
    }

  ElementSettings settings;
  settings.finite_deformation = false;
  settings.bulk_viscosity     = false;
  const double        dt      = 1e-6;
  const unsigned int  n       = patch.X.size();
  std::vector<double> u(n, 0.), v(n), f(n);
  // Δu = (tr Δε / 3) X, so that Δε = (tr Δε / 3) I in every element.
  for (unsigned int i = 0; i < n; ++i)
    v[i] = step_strain / 3. * patch.X[i] / dt;
  const auto advance = [&]() {
    for (unsigned int i = 0; i < n; ++i)
      u[i] += dt * v[i];
    std::fill(f.begin(), f.end(), 0.);
    const NodalView view{patch.X.data(), u.data(), v.data(), f.data()};
    compute_internal_forces(ice, settings, dt, view, elements, 0, elements.size());
  };

  advance();
  advance();
  const double elastic_work = 0.5 * K * (2 * step_strain) * (2 * step_strain);
  bool         elastic      = true;
  for (unsigned int e = 0; e < elements.size(); ++e)
    elastic = elastic && elements.plastic_energy[e] == 0 &&
              testing::relatively_close(elements.internal_energy[e],
                                        elastic_work * elements.reference_volume[e], 1e-10);
  check(elastic, "two elastic steps: plastic energy 0, internal energy 1/2 K (2e-4)^2 V = " +
                   fmt(elastic_work * elements.reference_volume[0], 6) + " J per element");

  advance();
  const double crack_work = elastic_work + 0.5 * K * 2 * step_strain * step_strain;
  bool         dissipated = true;
  for (unsigned int e = 0; e < elements.size(); ++e)
    dissipated = dissipated && Material::TsaiWuIce::is_cracked(elements.history_row(e)) &&
                 elements.plastic_energy[e] == elements.internal_energy[e] &&
                 testing::relatively_close(elements.internal_energy[e],
                                           crack_work * elements.reference_volume[e], 1e-10);
  check(dissipated, "third step cracks every element: plastic = internal = K (1/2 (2e-4)^2 + "
                    "1/2 2e-4 1e-4) V = " +
                      fmt(crack_work * elements.reference_volume[0], 6) + " J per element");

  const std::vector<double> plastic_before = elements.plastic_energy;
  advance();
  check(elements.plastic_energy == plastic_before && elements.internal_energy == plastic_before,
        "a fourth step on the open cracks changes no energy");
  return testing::finish();
}
