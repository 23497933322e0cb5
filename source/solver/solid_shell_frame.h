#pragma once

// The corotational frame, Jacobian and hourglass measures of a solid-shell
// element (doc/formulation.md, "Solid-shell element"), shared by its kernel
// and its geometry. Each function is a template of the number type: double,
// or SimdLanes for one element per SIMD lane (the kernel's vectorised form).

#include <ice_impact/solver/hexahedron.h>
#include <ice_impact/utilities/simd_lanes.h>

#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    namespace SolidShellFrame
    {
      /** Stored hourglass measures (doc/formulation.md, "Solid-shell element"). */
      constexpr unsigned int n_hourglass = 7;

      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline Number
      norm(const Number (&v)[3])
      {
        return lane_sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      }

      /**
       * The corotational frame of the element with modal coordinates @p a:
       * e3 normal to the mid-surface (a1 x a2), e1 and e2 at ±45° to the
       * bisector of a1 and a2, so that the frame does not depend on which
       * in-plane axis is first and follows the element's mean in-plane
       * rotation (rows of @p Q are e1, e2, e3).
       */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline void
      local_frame(const Number (&a)[8][3], Number (&Q)[3][3])
      {
        Number n[3] = {0., 0., 0.};
        Hexahedron::cross(a[1], a[2], 1., n);
        const Number nn = norm(n);
        Number       c[3];
        const Number l1 = norm(a[1]), l2 = norm(a[2]);
        for (unsigned int i = 0; i < 3; ++i)
          {
            n[i] /= nn;
            c[i] = a[1][i] / l1 + a[2][i] / l2;
          }
        const Number cn = c[0] * n[0] + c[1] * n[1] + c[2] * n[2];
        for (unsigned int i = 0; i < 3; ++i)
          c[i] -= cn * n[i];
        const Number lc = norm(c);
        for (unsigned int i = 0; i < 3; ++i)
          c[i] /= lc;
        Number d[3] = {0., 0., 0.};
        Hexahedron::cross(n, c, 1., d);
        for (unsigned int i = 0; i < 3; ++i)
          {
            Q[0][i] = (c[i] - d[i]) * M_SQRT1_2;
            Q[1][i] = (c[i] + d[i]) * M_SQRT1_2;
            Q[2][i] = n[i];
          }
      }

      /** out_p = Q in_p for each mode (global to local components). */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline void
      to_local(const Number (&Q)[3][3], const Number (&in)[8][3], Number (&out)[8][3])
      {
        for (unsigned int p = 0; p < 8; ++p)
          for (unsigned int i = 0; i < 3; ++i)
            out[p][i] = Q[i][0] * in[p][0] + Q[i][1] * in[p][1] + Q[i][2] * in[p][2];
      }

      /**
       * Jacobian J_ij = ∂x_i/∂ξ_j at (0, 0, ζ) of the local modes @p a:
       * columns a1 + ζ a5, a2 + ζ a6, a4. Returns det J and J⁻¹.
       */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline Number
      jacobian_inverse(const Number (&a)[8][3], const double zeta, Number (&Ji)[3][3])
      {
        Number J[3][3];
        for (unsigned int i = 0; i < 3; ++i)
          {
            J[i][0] = a[1][i] + zeta * a[5][i];
            J[i][1] = a[2][i] + zeta * a[6][i];
            J[i][2] = a[4][i];
          }
        const Number det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                           J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        const Number r = 1. / det;
        Ji[0][0]       = r * (J[1][1] * J[2][2] - J[1][2] * J[2][1]);
        Ji[0][1]       = r * (J[0][2] * J[2][1] - J[0][1] * J[2][2]);
        Ji[0][2]       = r * (J[0][1] * J[1][2] - J[0][2] * J[1][1]);
        Ji[1][0]       = r * (J[1][2] * J[2][0] - J[1][0] * J[2][2]);
        Ji[1][1]       = r * (J[0][0] * J[2][2] - J[0][2] * J[2][0]);
        Ji[1][2]       = r * (J[0][2] * J[1][0] - J[0][0] * J[1][2]);
        Ji[2][0]       = r * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        Ji[2][1]       = r * (J[0][1] * J[2][0] - J[0][0] * J[2][1]);
        Ji[2][2]       = r * (J[0][0] * J[1][1] - J[0][1] * J[1][0]);
        return det;
      }

      /** The modes whose derivative does not vanish at (0, 0, ζ), and which column they feed. */
      constexpr unsigned int linear_mode[3] = {1, 2, 4};

      /**
       * Hourglass-mode parts orthogonal to every linear field:
       * q_p = ũ_p - L0 a_p for p = 3, 5, 6, 7 (L0 the gradient at the
       * centre), as in Flanagan & Belytschko (1981); q[0..3] = q3, q5, q6, q7.
       */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline void
      orthogonal_modes(const Number (&du)[8][3], const Number (&a)[8][3], const Number (&J0i)[3][3],
                       Number (&q)[4][3])
      {
        constexpr unsigned int modes[4] = {3, 5, 6, 7};
        for (unsigned int m = 0; m < 4; ++m)
          {
            const unsigned int p = modes[m];
            // (J0⁻¹ a_p)_c: how much of mode p the linear field of column c explains.
            Number s[3];
            for (unsigned int c = 0; c < 3; ++c)
              s[c] = J0i[c][0] * a[p][0] + J0i[c][1] * a[p][1] + J0i[c][2] * a[p][2];
            for (unsigned int i = 0; i < 3; ++i)
              q[m][i] = du[p][i] - (du[1][i] * s[0] + du[2][i] * s[1] + du[4][i] * s[2]);
          }
      }

      /**
       * The seven hourglass measures from the orthogonal modes @p q and the
       * half lengths A, B (in-plane) and H (thickness): in-plane ξη and ξηζ
       * modes of u1 and u2; the linear variation of the transverse shear
       * strains, B ∂γ13/∂y = q6_1/H + q3_3/A and A ∂γ23/∂x = q5_2/H + q3_3/B,
       * which vanishes for a twisted plate (w = xy with its normal
       * rotations) and so does not stiffen twist; and the ξηζ mode of u3.
       */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline void
      hourglass_measures(const Number (&q)[4][3], const Number &A, const Number &B, const Number &H,
                         Number (&h)[n_hourglass])
      {
        h[0] = q[0][0];
        h[1] = q[0][1];
        h[2] = q[3][0];
        h[3] = q[3][1];
        h[4] = q[2][0] / H + q[0][2] / A;
        h[5] = q[1][1] / H + q[0][2] / B;
        h[6] = q[3][2];
      }
    } // namespace SolidShellFrame
  } // namespace Solver
} // namespace IceImpact
