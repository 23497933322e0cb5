#pragma once

#include <deal.II/base/config.h>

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
     *
     * The transforms take any number type with double arithmetic: double,
     * or SimdLanes (utilities/simd_lanes.h), one element per SIMD lane.
     */
    namespace Hexahedron
    {
      /** The modes that are neither constant nor linear: ξη, ξζ, ηζ, ξηζ. */
      constexpr unsigned int hourglass_modes[4] = {3, 5, 6, 7};
      /** The linear modes ξ, η, ζ and the bilinear ones that enter V. */
      constexpr unsigned int gradient_modes[6] = {1, 2, 3, 4, 5, 6};

      /**
       * a_p = (1/8) Σ_I Λ_pI x_I for each of the 3 components: a butterfly
       * along ξ, η, ζ, kept in registers (storing and re-reading partial
       * results stalls store forwarding).
       */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline void
      to_modes(const Number (&x)[8][3], Number (&a)[8][3])
      {
        for (unsigned int c = 0; c < 3; ++c)
          {
            const Number s01 = x[0][c] + x[1][c], d01 = x[1][c] - x[0][c];
            const Number s23 = x[2][c] + x[3][c], d23 = x[3][c] - x[2][c];
            const Number s45 = x[4][c] + x[5][c], d45 = x[5][c] - x[4][c];
            const Number s67 = x[6][c] + x[7][c], d67 = x[7][c] - x[6][c];
            const Number p0 = s01 + s23, p2 = s23 - s01, p1 = d01 + d23, p3 = d23 - d01;
            const Number p4 = s45 + s67, p6 = s67 - s45, p5 = d45 + d67, p7 = d67 - d45;
            a[0][c] = 0.125 * (p0 + p4);
            a[4][c] = 0.125 * (p4 - p0);
            a[1][c] = 0.125 * (p1 + p5);
            a[5][c] = 0.125 * (p5 - p1);
            a[2][c] = 0.125 * (p2 + p6);
            a[6][c] = 0.125 * (p6 - p2);
            a[3][c] = 0.125 * (p3 + p7);
            a[7][c] = 0.125 * (p7 - p3);
          }
      }

      /** f_I = (1/8) Σ_p Λ_pI F_p (the transpose butterfly, scaled). */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline void
      from_modes(const Number (&F)[8][3], Number (&f)[8][3])
      {
        for (unsigned int c = 0; c < 3; ++c)
          {
            // ζ, then η, then ξ (transposes of the forward stages).
            const Number q0 = F[0][c] - F[4][c], q4 = F[0][c] + F[4][c];
            const Number q1 = F[1][c] - F[5][c], q5 = F[1][c] + F[5][c];
            const Number q2 = F[2][c] - F[6][c], q6 = F[2][c] + F[6][c];
            const Number q3 = F[3][c] - F[7][c], q7 = F[3][c] + F[7][c];
            const Number r0 = q0 - q2, r2 = q0 + q2, r1 = q1 - q3, r3 = q1 + q3;
            const Number r4 = q4 - q6, r6 = q4 + q6, r5 = q5 - q7, r7 = q5 + q7;
            f[0][c] = 0.125 * (r0 - r1);
            f[1][c] = 0.125 * (r0 + r1);
            f[2][c] = 0.125 * (r2 - r3);
            f[3][c] = 0.125 * (r2 + r3);
            f[4][c] = 0.125 * (r4 - r5);
            f[5][c] = 0.125 * (r4 + r5);
            f[6][c] = 0.125 * (r6 - r7);
            f[7][c] = 0.125 * (r6 + r7);
          }
      }

      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline void
      cross(const Number (&u)[3], const Number (&v)[3], const double s, Number (&out)[3])
      {
        out[0] += s * (u[1] * v[2] - u[2] * v[1]);
        out[1] += s * (u[2] * v[0] - u[0] * v[2]);
        out[2] += s * (u[0] * v[1] - u[1] * v[0]);
      }

      /**
       * The exact volume and its modal gradient g_p = ∂V/∂a_p (g_0 = g_7 = 0)
       * of the hexahedron with modal coordinates @p a. Written out on local
       * variables so that the compiler keeps everything in registers.
       */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline Number
      volume_gradient(const Number (&a)[8][3], Number (&g)[8][3])
      {
        constexpr double e = 8. / 3.;
        // A = a1 (ξ), B = a2 (η), C = a4 (ζ), F = a3 (ξη), E = a5 (ξζ), D = a6 (ηζ).
        const Number A0 = a[1][0], A1 = a[1][1], A2 = a[1][2];
        const Number B0 = a[2][0], B1 = a[2][1], B2 = a[2][2];
        const Number C0 = a[4][0], C1 = a[4][1], C2 = a[4][2];
        const Number F0 = a[3][0], F1 = a[3][1], F2 = a[3][2];
        const Number E0 = a[5][0], E1 = a[5][1], E2 = a[5][2];
        const Number D0 = a[6][0], D1 = a[6][1], D2 = a[6][2];
#define ICE_IMPACT_CROSS(X, Y, n)                                               \
  const Number n##0 = X##1 * Y##2 - X##2 * Y##1, n##1 = X##2 * Y##0 - X##0 * Y##2, \
               n##2 = X##0 * Y##1 - X##1 * Y##0
        ICE_IMPACT_CROSS(B, C, BC);
        ICE_IMPACT_CROSS(E, F, EF);
        ICE_IMPACT_CROSS(C, A, CA);
        ICE_IMPACT_CROSS(D, F, DF);
        ICE_IMPACT_CROSS(A, B, AB);
        ICE_IMPACT_CROSS(D, E, DE);
        ICE_IMPACT_CROSS(F, B, FB);
        ICE_IMPACT_CROSS(E, C, EC);
        ICE_IMPACT_CROSS(F, A, FA);
        ICE_IMPACT_CROSS(C, D, CD);
        ICE_IMPACT_CROSS(B, D, BD);
        ICE_IMPACT_CROSS(A, E, AE);
#undef ICE_IMPACT_CROSS
        g[0][0] = g[0][1] = g[0][2] = g[7][0] = g[7][1] = g[7][2] = 0.;
        g[1][0] = 8. * BC0 - e * EF0, g[1][1] = 8. * BC1 - e * EF1, g[1][2] = 8. * BC2 - e * EF2;
        g[2][0] = 8. * CA0 + e * DF0, g[2][1] = 8. * CA1 + e * DF1, g[2][2] = 8. * CA2 + e * DF2;
        g[4][0] = 8. * AB0 - e * DE0, g[4][1] = 8. * AB1 - e * DE1, g[4][2] = 8. * AB2 - e * DE2;
        g[6][0] = e * (FB0 - EC0), g[6][1] = e * (FB1 - EC1), g[6][2] = e * (FB2 - EC2);
        g[5][0] = -e * (FA0 + CD0), g[5][1] = -e * (FA1 + CD1), g[5][2] = -e * (FA2 + CD2);
        g[3][0] = e * (BD0 - AE0), g[3][1] = e * (BD1 - AE1), g[3][2] = e * (BD2 - AE2);
        // V = 8 [A,B,C] + 8/3 ([B,D,F] - [A,E,F] - [C,D,E]).
        return 8. * (A0 * BC0 + A1 * BC1 + A2 * BC2) +
               e * ((F0 * BD0 + F1 * BD1 + F2 * BD2) - (A0 * EF0 + A1 * EF1 + A2 * EF2) -
                    (C0 * DE0 + C1 * DE1 + C2 * DE2));
      }
    } // namespace Hexahedron
  }   // namespace Solver
} // namespace IceImpact
