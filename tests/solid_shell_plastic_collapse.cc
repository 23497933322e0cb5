// Plastic collapse of a fully clamped plate strip under a central line load,
// solid-shell elements one through the thickness, J2 steel with its
// bilinear hardening (σ_y = 285 MPa, E_t = 1 GPa; doc/steel_model.md),
// 5 Gauss points through the thickness (doc/formulation.md, "Solid-shell
// element"). L = 0.9 m, b = 112.5 mm, t = 20 mm, 8 x 1 x 1 elements, in
// cylindrical bending (u_y = 0 everywhere: a strip of a wide plate, plane
// strain, whose von Mises yield stress in the plane is σ_0 = 2 σ_y / √3):
// the elastic deflection at the limit load, σ_0 L² / (8 E' t) = 0.36 t, is
// small against the deflections compared. The centre nodes are driven
// down slowly (displacement control) with light damping; the load is
// their reaction. (A narrow strip with free edges is no beam at this mesh:
// with one element across its width the hinge elements' anticlastic
// curvature and plastic contraction are tied to their elastic neighbours,
// +12 % at w = 2 t.)
//
// Reference: the rigid-plastic strip with hinges at both ends and the
// centre, limit load P_c = 8 M_p / L, M_p = σ_0 b t² / 4; with the ends
// held axially, membrane action (exact for the rectangular section's
// interaction M/M_p + (N/N_p)² = 1; Jones, Structural Impact, §7.2):
// P / P_c = 1 + (w/t)² for w ≤ t, 2 w / t for w ≥ t. Checked within 10 %
// at w = t (plastic collapse with the first membrane force) and at
// w = 2 t and 2.5 t (membrane action: P = 4 N_p w / L, N_p = σ_0 b t).

#include <deal.II/grid/grid_generator.h>

#include "shell_driver.h"
#include "tests.h"

using testing::check;
using testing::fmt;

namespace
{
  constexpr double L = 0.9, b = 0.1125, t = 0.02;
  constexpr double E = 2.1e11, sigma_y = 285e6, rho = 7890;
} // namespace

int
main()
{
  dealii::Triangulation<3> mesh;
  dealii::GridGenerator::subdivided_hyper_rectangle(mesh, {8, 1, 1}, dealii::Point<3>(0, 0, 0),
                                                    dealii::Point<3>(L, b, t));
  IceImpact::Solver::ElementSettings settings;
  testing::ShellDriver model(mesh, testing::hull_steel(true, "  set Erosion = false\n"), settings);
  const double         tol = 1e-9, w_end = 2.5 * t, duration = 0.3;
  std::vector<unsigned int> centre;
  for (unsigned int k = 0; k < model.n_nodes; ++k)
    {
      const dealii::Point<3> x = model.position(k);
      model.prescribe(k, 1);
      if (x[0] < tol || x[0] > L - tol)
        for (unsigned int c = 0; c < 3; ++c)
          model.prescribe(k, c);
      if (std::abs(x[0] - L / 2) < tol)
        {
          model.prescribe(k, 2, -w_end / duration);
          centre.push_back(k);
        }
    }
  const double sigma_0 = 2 * sigma_y / std::sqrt(3.);
  const double M_p = sigma_0 * b * t * t / 4, P_c = 8 * M_p / L;
  const double omega = 22.37 / (L * L) * std::sqrt(E * t * t / (12 * rho));
  // Load at the deflections checked, from the step that passes each.
  const std::vector<double> marks = {1., 2., 2.5};
  std::vector<double>       load(marks.size(), 0.);
  model.run(duration, [](double, auto &) {}, 0.1 * omega, [&]() {
    const double w = -model.mean_displacement(centre, 2);
    for (unsigned int k = 0; k < marks.size(); ++k)
      if (load[k] == 0 && w >= marks[k] * t * (1 - 1e-9))
        load[k] = -model.reaction_sum(centre, 2);
  });
  testing::log() << model.steps << " steps of " << fmt(model.dt) << " s; P_c = 8 M_p / L = "
                 << fmt(P_c / 1e3, 4) << " kN\n";
  for (unsigned int k = 0; k < marks.size(); ++k)
    {
      const double r      = marks[k];
      const double theory = P_c * (r <= 1 ? 1 + r * r : 2 * r);
      check(testing::relatively_close(load[k], theory, 0.10),
            "w = " + fmt(r, 2) + " t: load " + fmt(load[k] / 1e3, 4) + " kN, rigid-plastic " +
              fmt(theory / 1e3, 4) + " kN = " + fmt(theory / P_c, 3) + " P_c (error " +
              fmt(100 * (load[k] / theory - 1), 2) + " %, within 10 %)");
    }
  return testing::finish();
}
