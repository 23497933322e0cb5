#include <ice_impact/material/elastic_constants.h>
#include <ice_impact/solver/hexahedron.h>
#include <ice_impact/solver/solid_shell_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "solid_shell_frame.h"

namespace IceImpact
{
  namespace Solver
  {
    using namespace SolidShellFrame;

    namespace SolidShell
    {
      std::array<unsigned int, 8>
      thickness_order(const double (&X)[8][3])
      {
        double a[8][3];
        Hexahedron::to_modes(X, a);
        const double l[3] = {norm(a[1]), norm(a[2]), norm(a[4])};
        const unsigned int thin = std::min_element(l, l + 3) - l;
        std::array<unsigned int, 8> order;
        for (unsigned int v = 0; v < 8; ++v)
          {
            const unsigned int b0 = v & 1, b1 = (v >> 1) & 1, b2 = (v >> 2) & 1;
            // New axes (ξ', η', ζ') = cyclic shift of the old ones ending in the thin one.
            if (thin == 2)
              order[v] = v;
            else if (thin == 0) // (η, ζ, ξ)
              order[v] = b2 | (b0 << 1) | (b1 << 2);
            else // (ζ, ξ, η)
              order[v] = b1 | (b2 << 1) | (b0 << 2);
          }
        return order;
      }


      void
      gauss_rule(const unsigned int n, double *points, double *weights)
      {
        // Golub-Welsch would do; Newton on the Legendre polynomial is shorter.
        for (unsigned int k = 0; k < n; ++k)
          {
            double x = -std::cos(M_PI * (k + 0.75) / (n + 0.5));
            double dp = 1;
            for (unsigned int it = 0; it < 100; ++it)
              {
                double p0 = 1, p1 = x;
                for (unsigned int j = 2; j <= n; ++j)
                  {
                    const double p2 = ((2 * j - 1) * x * p1 - (j - 1) * p0) / j;
                    p0              = p1;
                    p1              = p2;
                  }
                const double pn = n == 0 ? 1 : (n == 1 ? x : p1);
                const double pm = n == 1 ? 1 : p0;
                dp              = n * (x * pn - pm) / (x * x - 1);
                const double dx = pn / dp;
                x -= dx;
                if (std::abs(dx) < 1e-16)
                  break;
              }
            points[k]  = x;
            weights[k] = 2 / ((1 - x * x) * dp * dp);
          }
      }


      Lengths
      lengths(const double (&X)[8][3], const double minimum_in_plane)
      {
        double a[8][3], g[8][3];
        Hexahedron::to_modes(X, a);
        Lengths l;
        l.volume = Hexahedron::volume_gradient(a, g);
        // |∂V/∂a_p| is twice the mid-section normal to p (hexahedron.h).
        const unsigned int modes[3] = {1, 2, 4};
        for (unsigned int d = 0; d < 3; ++d)
          l.across[d] = 2 * l.volume / norm(g[modes[d]]);
        const double longest = *std::max_element(l.across.begin(), l.across.end());
        l.in_plane           = longest;
        for (const double length : l.across)
          if (length >= 0.5 * longest)
            l.in_plane = std::min(l.in_plane, length);
        l.in_plane = std::max(l.in_plane, minimum_in_plane);
        return l;
      }


      std::array<double, 3>
      pair_mass(const double (&X)[8][3], const double density, const double ratio,
                const double minimum_in_plane)
      {
        // Modes that vary across d have the modal mass ρV (lumped) plus
        // 16 β_d: their frequencies drop by sqrt(1 + 16 β_d / ρV). The
        // stiffest, the stretch across d, has ω = 2c / l_d; the in-plane
        // modes reach 2c / l_s. So 1 + 16 β_d / ρV = (ratio l_s / l_d)².
        const Lengths         l = lengths(X, minimum_in_plane);
        std::array<double, 3> beta{};
        for (unsigned int d = 0; d < 3; ++d)
          if (l.across[d] < l.in_plane)
            {
              const double r = ratio * l.in_plane / l.across[d];
              beta[d]        = std::max(0., density * l.volume * (r * r - 1) / 16.);
            }
        return beta;
      }
    } // namespace SolidShell


    double
    solid_shell_stable_time_step(const Material::Interface &model,
                                 const NodalView &          nodal,
                                 const ElementArrays &      elements,
                                 const unsigned int         begin,
                                 const unsigned int         end,
                                 const bool                 current_configuration,
                                 const bool                 mass_scaled,
                                 const double               minimum_in_plane)
    {
      double dt = std::numeric_limits<double>::infinity();
      if (model.p_wave_modulus() <= 0)
        return dt;
      // With the thickness modes mass-scaled, the thickness strain cannot
      // follow the fastest in-plane modes, and an element's highest mode
      // is its dilatation at the modulus λ + 2G + 2λ = 3K rather than
      // λ + 2G (measured by power iteration on M_s⁻¹K: a free element
      // reaches ω = 2 sqrt(3K/ρ)/l, a free 4 x 4 plate 1.12 · 2c/l;
      // doc/formulation.md, "Selective mass scaling").
      double modulus = model.p_wave_modulus();
      if (mass_scaled)
        if (const Material::ElasticConstants *elastic = model.isotropic_elasticity())
          modulus += 2 * elastic->lame_lambda;
      for (unsigned int e = begin; e < end; ++e)
        {
          if (elements.states[e].failed)
            continue;
          double x[8][3];
          gather_positions(nodal, elements.nodes[e], current_configuration, x);
          const SolidShell::Lengths l = SolidShell::lengths(x, mass_scaled ? minimum_in_plane : 0.);
          const double              V = l.volume;
          const double length = mass_scaled ? l.in_plane : *std::min_element(l.across.begin(), l.across.end());
          const double rho = elements.density[e] * elements.reference_volume[e] / std::max(V, 1e-300);
          const double c   = std::sqrt(modulus / rho);
          dt               = std::min(dt, (V > 0 ? length : 0.) / c);
        }
      return dt;
    }
  } // namespace Solver
} // namespace IceImpact
