#pragma once

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Kinematics of the trilinear hexahedron in modal form, the basis of the
     * one-point (uniform-strain) element of Flanagan & Belytschko (1981).
     *
     * With deal.II's vertex order (vertex I at ξ_I, η_I, ζ_I ∈ {-1, 1},
     * lexicographic), the map x(ξ) = Σ_I N_I(ξ) x_I is written as
     *   x = a_0 + a_1 ξ + a_2 η + a_4 ζ + a_3 ξη + a_5 ξζ + a_6 ηζ + a_7 ξηζ,
     * a_p = (1/8) Σ_I Λ_pI x_I, where bit 0/1/2 of p says whether the
     * monomial contains ξ/η/ζ, and Λ_pI is that monomial at vertex I.
     * Λ Λᵀ = 8 I, so x_I = Σ_p Λ_pI a_p. Both transforms are butterflies.
     *
     * The exact volume of the trilinear hexahedron is (derived with sympy,
     * checked against 2x2x2 Gauss quadrature)
     *   V = 8 [a1,a2,a4] + 8/3 ([a2,a6,a3] - [a1,a5,a3] - [a4,a6,a5]),
     * ([·,·,·] the triple product); it does not depend on a_7. Its gradient
     * g_p = ∂V/∂a_p gives the volume-averaged shape function gradients of
     * the uniform-strain element, b_I = (1/V) ∂V/∂x_I
     * = (1/(8V)) Σ_p Λ_pI g_p, for which the patch test is passed exactly on
     * arbitrary hexahedra. Then the velocity gradient is
     * L = (1/V) Σ_p ṽ_p ⊗ g_p and the nodal forces of a stress σ are
     * f_I = (1/8) Σ_p Λ_pI (σ g_p).
     */
    namespace Hexahedron
    {
      /** The modes that are neither constant nor linear: ξη, ξζ, ηζ, ξηζ. */
      constexpr unsigned int hourglass_modes[4] = {3, 5, 6, 7};
      /** The linear modes ξ, η, ζ and the bilinear ones that enter V. */
      constexpr unsigned int gradient_modes[6] = {1, 2, 3, 4, 5, 6};

      /** a_p = (1/8) Σ_I Λ_pI x_I for each of the 3 components. */
      inline void
      to_modes(const double (&x)[8][3], double (&a)[8][3])
      {
        double t[8][3];
        for (unsigned int c = 0; c < 3; ++c)
          {
            // Axis ξ (stride 1), then η (stride 2), then ζ (stride 4).
            for (unsigned int I = 0; I < 8; I += 2)
              {
                t[I][c]     = x[I][c] + x[I + 1][c];
                t[I + 1][c] = x[I + 1][c] - x[I][c];
              }
            for (unsigned int I : {0u, 1u, 4u, 5u})
              {
                a[I][c]     = t[I][c] + t[I + 2][c];
                a[I + 2][c] = t[I + 2][c] - t[I][c];
              }
            for (unsigned int I = 0; I < 4; ++I)
              {
                t[I][c]     = 0.125 * (a[I][c] + a[I + 4][c]);
                t[I + 4][c] = 0.125 * (a[I + 4][c] - a[I][c]);
              }
            for (unsigned int I = 0; I < 8; ++I)
              a[I][c] = t[I][c];
          }
      }

      /** f_I = (1/8) Σ_p Λ_pI F_p (the transpose transform, scaled). */
      inline void
      from_modes(const double (&F)[8][3], double (&f)[8][3])
      {
        double t[8][3];
        for (unsigned int c = 0; c < 3; ++c)
          {
            for (unsigned int I = 0; I < 4; ++I)
              {
                t[I][c]     = F[I][c] - F[I + 4][c];
                t[I + 4][c] = F[I][c] + F[I + 4][c];
              }
            for (unsigned int I : {0u, 1u, 4u, 5u})
              {
                f[I][c]     = t[I][c] - t[I + 2][c];
                f[I + 2][c] = t[I][c] + t[I + 2][c];
              }
            for (unsigned int I = 0; I < 8; I += 2)
              {
                t[I][c]     = 0.125 * (f[I][c] - f[I + 1][c]);
                t[I + 1][c] = 0.125 * (f[I][c] + f[I + 1][c]);
              }
            for (unsigned int I = 0; I < 8; ++I)
              f[I][c] = t[I][c];
          }
      }

      inline void
      cross(const double (&u)[3], const double (&v)[3], const double s, double (&out)[3])
      {
        out[0] += s * (u[1] * v[2] - u[2] * v[1]);
        out[1] += s * (u[2] * v[0] - u[0] * v[2]);
        out[2] += s * (u[0] * v[1] - u[1] * v[0]);
      }

      /**
       * The exact volume and its modal gradient g_p = ∂V/∂a_p (g_0 = g_7 = 0)
       * of the hexahedron with modal coordinates @p a.
       */
      inline double
      volume_gradient(const double (&a)[8][3], double (&g)[8][3])
      {
        constexpr double e = 8. / 3.;
        for (unsigned int p = 0; p < 8; ++p)
          g[p][0] = g[p][1] = g[p][2] = 0.;
        // p labels: A = a1 (ξ), B = a2 (η), C = a4 (ζ), F = a3 (ξη),
        // E = a5 (ξζ), D = a6 (ηζ).
        cross(a[2], a[4], 8., g[1]);
        cross(a[5], a[3], -e, g[1]);
        cross(a[4], a[1], 8., g[2]);
        cross(a[6], a[3], e, g[2]);
        cross(a[1], a[2], 8., g[4]);
        cross(a[6], a[5], -e, g[4]);
        cross(a[3], a[2], e, g[6]);
        cross(a[5], a[4], -e, g[6]);
        cross(a[3], a[1], -e, g[5]);
        cross(a[4], a[6], -e, g[5]);
        cross(a[2], a[6], e, g[3]);
        cross(a[1], a[5], -e, g[3]);
        // Euler: V is homogeneous of degree 3 in the a_p, so 3V = Σ_p a_p·g_p.
        double V = 0;
        for (unsigned int p = 1; p < 7; ++p)
          V += a[p][0] * g[p][0] + a[p][1] * g[p][1] + a[p][2] * g[p][2];
        return V / 3.;
      }
    } // namespace Hexahedron
  }   // namespace Solver
} // namespace IceImpact
