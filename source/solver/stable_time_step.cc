#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/hexahedron.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace IceImpact
{
  namespace Solver
  {
    double
    stable_time_step(const Material::Interface &model,
                     const NodalView &          nodal,
                     const ElementArrays &      elements,
                     const unsigned int         begin,
                     const unsigned int         end,
                     const bool                 current_configuration)
    {
      // Faces of the hexahedron in deal.II vertex numbering, vertices in
      // cyclic order.
      constexpr unsigned int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                            {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
      double dt = std::numeric_limits<double>::infinity();
      if (model.p_wave_modulus() <= 0)
        return dt;
      for (unsigned int e = begin; e < end; ++e)
        {
          if (elements.states[e].failed)
            continue;
          double x[8][3];
          gather_positions(nodal, elements.nodes[e], current_configuration, x);
          double a[8][3], g[8][3];
          Hexahedron::to_modes(x, a);
          const double V = Hexahedron::volume_gradient(a, g);
          double       max_area = 0;
          for (const auto &f : faces)
            {
              double d1[3], d2[3], n[3] = {0, 0, 0};
              for (unsigned int c = 0; c < 3; ++c)
                {
                  d1[c] = x[f[2]][c] - x[f[0]][c];
                  d2[c] = x[f[3]][c] - x[f[1]][c];
                }
              Hexahedron::cross(d1, d2, 0.5, n);
              max_area = std::max(max_area, std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
            }
          const double rho = elements.density[e] * elements.reference_volume[e] / std::max(V, 1e-300);
          const double c   = std::sqrt(model.p_wave_modulus() / rho);
          dt = std::min(dt, elements.step_factor[e] * (V > 0 ? V : 0.) / max_area / c);
        }
      return dt;
    }
  } // namespace Solver
} // namespace IceImpact
