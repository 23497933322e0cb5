// The Table 1 yield surfaces (paper Eq. 1; doc/ice_model.md): for every row
// the model's yield function vanishes on the pressure axis at p1 ≈ -10 MPa
// and p2 ≈ 100 MPa, its widest point is at p_c ≈ 45 MPa with the max
// sqrt(J2) computed from Table 1 in doc/ice_model.md, and colder surfaces
// are taller. The surface is probed numerically through the model
// (yield_surface_radius), not through the closed-form coefficients.

#include <ice_impact/material/tsai_wu_ice.h>
#include <ice_impact/material_point/material_point_run.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  // Root of g in [a, b] (g(a), g(b) of opposite sign) by bisection.
  template <typename F>
  double
  bisect(const F &g, double a, double b)
  {
    const bool increasing = g(b) > g(a);
    for (int i = 0; i < 200; ++i)
      {
        const double m = 0.5 * (a + b);
        ((g(m) > 0) == increasing ? b : a) = m;
      }
    return 0.5 * (a + b);
  }
} // namespace

int
main()
{
  dealii::ParameterHandler prm;
  Material::TsaiWuIce::declare_parameters(prm);
  Material::TsaiWuIce ice;
  ice.parse_parameters(prm);

  const double temperatures[] = {-1, -6, -11, -16};
  const double max_sqrt_J2[]  = {8.303, 9.797, 10.910, 14.120}; // doc/ice_model.md [MPa]
  double       previous_max   = 0;
  for (unsigned int i = 0; i < 4; ++i)
    {
      Material::PointState state;
      std::vector<double>  history(ice.history_names().size());
      state.temperature = temperatures[i];
      ice.initialize_point(state, history.data());
      // Hydrostatic stress -p I: f(p) = -(a0 + a1 p + a2 p²).
      const auto f_hydrostatic = [&](const double p) {
        Material::PointState s = state;
        for (unsigned int d = 0; d < 3; ++d)
          s.stress[d][d] = -p;
        return ice.yield_function(s, history.data());
      };
      const double p1 = bisect(f_hydrostatic, -50e6, 0.);
      const double p2 = bisect(f_hydrostatic, 50e6, 200e6);
      check(std::abs(p1 / 1e6 + 10.0) < 0.05,
            "T = " + fmt(temperatures[i]) + ": tensile intercept p1 = " + fmt(p1 / 1e6, 4) +
              " MPa (reference -10.0)");
      check(std::abs(p2 / 1e6 - 100.0) < 0.1,
            "T = " + fmt(temperatures[i]) + ": compressive intercept p2 = " + fmt(p2 / 1e6, 4) +
              " MPa (reference 100.0)");

      // Widest point: maximise the radius by golden-section search.
      const auto radius = [&](const double p) {
        return MaterialPoint::yield_surface_radius(ice, state, history.data(), p);
      };
      double a = 0, b = 90e6;
      for (int k = 0; k < 100; ++k)
        {
          const double c = b - 0.618034 * (b - a), d = a + 0.618034 * (b - a);
          (radius(c) > radius(d) ? b : a) = (radius(c) > radius(d) ? d : c);
        }
      const double pc = 0.5 * (a + b);
      const double rmax = radius(pc);
      check(std::abs(pc / 1e6 - 45.0) < 0.1,
            "T = " + fmt(temperatures[i]) + ": widest at p_c = " + fmt(pc / 1e6, 4) +
              " MPa (reference 45.0)");
      check(std::abs(rmax / 1e6 - max_sqrt_J2[i]) < 0.002,
            "T = " + fmt(temperatures[i]) + ": max sqrt(J2) = " + fmt(rmax / 1e6, 5) +
              " MPa (reference " + fmt(max_sqrt_J2[i], 5) + ")");
      check(rmax > previous_max, "colder surface is taller");
      previous_max = rmax;
    }
  return testing::finish();
}
