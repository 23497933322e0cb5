// 'Element/Hourglass modulus = tangent' (doc/formulation.md, "Hourglass
// forces that follow plastic flow"): one cube of perfectly plastic J2 steel
// sheared at constant rate, Δγ = 0.8 γ_y per step, while an hourglass mode
// (u_z ∝ ξη) grows by the same amount each step. The mode leaves the
// element's mean strain alone, so the point's path is the closed-form one:
// step 1 elastic, step 2 crosses the yield surface with the elastic share
// (τ_y − 0.8 τ_y) / (0.8 τ_y) = 1/4 of its deviatoric increment (radial
// return on a radial path), every later step fully plastic (share 0, so
// the floor). With the geometry fixed (small strain) each step's elastic
// hourglass increment is the same ΔQ, so the tangent form must hold
// Q_n = ΔQ Σ_k s_k and have done the work Σ_k (Q_{k−1} + ½ s_k ΔQ)·Δq,
// for either hourglass control and either kernel. A linear-elastic cube
// under the same motion keeps exactly the elastic form's hourglass forces.

#include <ice_impact/material/j2_steel.h>
#include <ice_impact/material/linear_elastic.h>
#include <ice_impact/solver/element_kernel.h>

#include <cmath>
#include "patch_mesh.h"
#include "tests.h"

using namespace IceImpact;
using namespace IceImpact::Solver;
using testing::check;
using testing::fmt;

namespace
{
  struct History
  {
    std::vector<std::array<double, 12>> hourglass; ///< Q after each step
    std::vector<double>                 energy;    ///< hourglass work after each step
  };

  /** Runs @p steps steps of the shear + hourglass motion on element 0. */
  History
  run(const Material::Interface &material, const ElementSettings &settings, const testing::PatchMesh &patch,
      const double shear_step, const double mode_step, const unsigned int steps)
  {
    const double        dt = 1e-6;
    ElementArrays       elements = patch.elements;
    std::vector<double> u(27 * 3, 0.), v(27 * 3), f(27 * 3);
    History             history;
    for (unsigned int n = 0; n < steps; ++n)
      {
        for (unsigned int node = 0; node < 27; ++node)
          {
            const double *x = &patch.X[3 * node];
            // Simple shear split symmetrically (ε_xy = γ/2, no rotation), and
            // the ξη mode of u_z about element 0's centre (0.25, 0.25, 0.25).
            const double du[3] = {0.5 * shear_step * x[1], 0.5 * shear_step * x[0],
                                  mode_step * (x[0] < 0.25 ? -1 : 1) * (x[1] < 0.25 ? -1 : 1)};
            for (unsigned int c = 0; c < 3; ++c)
              {
                u[3 * node + c] += du[c];
                v[3 * node + c] = du[c] / dt;
              }
          }
        std::fill(f.begin(), f.end(), 0.);
        const NodalView view{patch.X.data(), u.data(), v.data(), f.data()};
        compute_internal_forces(material, settings, dt, view, elements, 0, 1);
        history.hourglass.push_back(elements.hourglass[0]);
        history.energy.push_back(elements.hourglass_energy[0]);
      }
    return history;
  }

  double
  dot(const std::array<double, 12> &a, const std::array<double, 12> &b)
  {
    double sum = 0;
    for (unsigned int k = 0; k < 12; ++k)
      sum += a[k] * b[k];
    return sum;
  }
} // namespace

int
main()
{
  const testing::PatchMesh patch(0.);

  dealii::ParameterHandler steel_prm;
  Material::J2Steel::declare_parameters(steel_prm);
  steel_prm.set("Tangent modulus", "0");
  steel_prm.set("Erosion", "false");
  Material::J2Steel steel;
  steel.parse_parameters(steel_prm);
  dealii::ParameterHandler elastic_prm;
  Material::LinearElastic::declare_parameters(elastic_prm);
  Material::LinearElastic elastic;
  elastic.parse_parameters(elastic_prm);

  // γ_y = τ_y / G with τ_y = σ_y / √3 (von Mises), the Table 2 steel.
  const double       E = 2.1e11, nu = 0.3, G = E / (2 * (1 + nu)), yield = 285e6;
  const double       shear_step = 0.8 * yield / std::sqrt(3.) / G;
  const double       mode_step  = 1e-4; // mode displacement per step [m]
  const unsigned int steps      = 10;
  const double       floor      = 0.05;
  std::vector<double> scale(steps, floor);
  scale[0] = 1;    // elastic
  scale[1] = 0.25; // crosses the yield surface
  testing::log() << "shear per step " << fmt(shear_step, 4) << " (0.8 gamma_y), hourglass floor " << floor
                 << '\n';

  using Control = ElementSettings::HourglassControl;
  for (const Control control : {Control::stiffness, Control::assumed_strain})
    for (const bool vectorized : {false, true})
      {
        ElementSettings settings;
        settings.finite_deformation      = false;
        settings.hourglass_control       = control;
        settings.vectorized              = vectorized;
        settings.bulk_viscosity          = false;
        settings.hourglass_tangent_floor = floor;
        const History elastic_form = run(steel, settings, patch, shear_step, mode_step, steps);
        settings.tangent_hourglass = true;
        const History tangent_form = run(steel, settings, patch, shear_step, mode_step, steps);

        // The elastic form's increment of one step, and the generalised
        // displacement Δq it works through: the work of a step with Q fixed
        // at ΔQ is ΔQ·Δq.
        const std::array<double, 12> &increment = elastic_form.hourglass[0];
        const double                  step_work = 2 * elastic_form.energy[0]; // ½ ΔQ·Δq per elastic step
        double worst_force = 0, worst_work = 0, sum = 0, work = 0;
        for (unsigned int n = 0; n < steps; ++n)
          {
            const double previous = sum;
            sum += scale[n];
            work += (previous + 0.5 * scale[n]) * step_work;
            for (unsigned int k = 0; k < 12; ++k)
              worst_force = std::max(worst_force, std::abs(tangent_form.hourglass[n][k] - sum * increment[k]));
            worst_work = std::max(worst_work, std::abs(tangent_form.energy[n] - work) / work);
          }
        worst_force /= std::sqrt(dot(increment, increment));
        const std::string name = std::string(control == Control::stiffness ? "stiffness" : "assumed strain") +
                                 (vectorized ? ", vectorised" : ", one at a time");
        check(dot(increment, increment) > 0, name + ": the mode is resisted");
        // The elastic form itself: Q_n = n ΔQ.
        double worst_elastic = 0;
        for (unsigned int n = 0; n < steps; ++n)
          for (unsigned int k = 0; k < 12; ++k)
            worst_elastic = std::max(worst_elastic, std::abs(elastic_form.hourglass[n][k] - (n + 1) * increment[k]));
        check(worst_elastic < 1e-9 * std::sqrt(dot(increment, increment)),
              name + ": elastic modulus, Q_n = n dQ whatever the point does");
        check(worst_force < 1e-9, name + ": tangent modulus, Q_n = dQ (1 + 1/4 + floor (n - 2)) to 1e-9 |dQ|");
        check(worst_work < 1e-9, name + ": tangent modulus, hourglass work of the closed form to 1e-9");

        // Elastic material: identical to the last bit.
        settings.tangent_hourglass = false;
        const History reference    = run(elastic, settings, patch, shear_step, mode_step, steps);
        settings.tangent_hourglass = true;
        const History same         = run(elastic, settings, patch, shear_step, mode_step, steps);
        check(reference.hourglass == same.hourglass && reference.energy == same.energy,
              name + ": linear-elastic element, hourglass forces and work bitwise unchanged");
      }
  return testing::finish();
}
