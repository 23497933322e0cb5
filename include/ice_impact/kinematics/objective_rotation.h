#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace IceImpact
{
  namespace Kinematics
  {
    using dealii::SymmetricTensor;
    using dealii::Tensor;

    /**
     * Incrementally objective update of a hypoelastic-plastic model
     * (Hughes & Winget 1980): with L = ∂Δu/∂x_{n+½}, the gradient of the
     * step's displacement increment with respect to the mid-step
     * configuration, the step's strain increment is Δε = sym L and its
     * rotation is R = (I - ½W)⁻¹ (I + ½W) with W = skew L. R is exactly
     * orthogonal for any step, and for a rigid rotation it is exactly the
     * rotation of the step.
     */
    inline Tensor<2, 3>
    hughes_winget_rotation(const Tensor<2, 3> &mid_step_displacement_gradient)
    {
      const Tensor<2, 3> W = 0.5 * (mid_step_displacement_gradient -
                                    dealii::transpose(mid_step_displacement_gradient));
      Tensor<2, 3> minus = dealii::unit_symmetric_tensor<3>();
      Tensor<2, 3> plus  = dealii::unit_symmetric_tensor<3>();
      minus -= 0.5 * W;
      plus += 0.5 * W;
      return dealii::invert(minus) * plus;
    }

    /** Δε = sym L (the strain increment that goes with the rotation above). */
    inline SymmetricTensor<2, 3>
    strain_increment(const Tensor<2, 3> &mid_step_displacement_gradient)
    {
      return dealii::symmetrize(mid_step_displacement_gradient);
    }

    /** R σ Rᵀ: carry a stress-like tensor along a rotation. */
    inline SymmetricTensor<2, 3>
    rotate(const SymmetricTensor<2, 3> &tensor, const Tensor<2, 3> &rotation)
    {
      const Tensor<2, 3> full = rotation * static_cast<Tensor<2, 3>>(tensor) *
                                dealii::transpose(rotation);
      return dealii::symmetrize(full);
    }

    /**
     * The Hughes-Winget rotation in closed form on plain arrays, for the
     * element kernels (@p Number: double, or several elements in SIMD
     * lanes): with W = skew L = [ω]ₓ and h = ω/2, the Cayley transform is
     * R = I + 2/(1 + h·h) ([h]ₓ + [h]ₓ²).
     */
    template <typename Number>
    DEAL_II_ALWAYS_INLINE inline void
    cayley_rotation(const Number (&L)[3][3], Number (&R)[3][3])
    {
      // [h]ₓ = W/2, W = (L - Lᵀ)/2.
      const Number h0      = 0.25 * (L[2][1] - L[1][2]);
      const Number h1      = 0.25 * (L[0][2] - L[2][0]);
      const Number h2      = 0.25 * (L[1][0] - L[0][1]);
      const Number c       = 2. / (1. + h0 * h0 + h1 * h1 + h2 * h2);
      const Number zero    = 0.;
      const Number H[3][3] = {{zero, -h2, h1}, {h2, zero, -h0}, {-h1, h0, zero}};
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          R[i][j] = (i == j ? 1. : 0.) +
                    c * (H[i][j] + H[i][0] * H[0][j] + H[i][1] * H[1][j] + H[i][2] * H[2][j]);
    }

    /**
     * t ← R t Rᵀ for a symmetric tensor held as a full 3 x 3 array (both
     * halves are read and written).
     */
    template <typename Number>
    DEAL_II_ALWAYS_INLINE inline void
    rotate_in_place(Number (&t)[3][3], const Number (&R)[3][3])
    {
      Number A[3][3]; // R t
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          A[i][j] = R[i][0] * t[0][j] + R[i][1] * t[1][j] + R[i][2] * t[2][j];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          t[i][j] = t[j][i] = A[i][0] * R[j][0] + A[i][1] * R[j][1] + A[i][2] * R[j][2];
    }

    /** t ← R t Rᵀ for a SymmetricTensor. */
    inline void
    rotate_in_place(SymmetricTensor<2, 3> &t, const double (&R)[3][3])
    {
      double full[3][3];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          full[i][j] = t[i][j];
      rotate_in_place(full, R);
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          t[i][j] = full[i][j];
    }

    /** Rotation by @p angle [rad] about the unit vector @p axis (Rodrigues). */
    Tensor<2, 3>
    rotation_matrix(const Tensor<1, 3> &axis, const double angle);
  } // namespace Kinematics
} // namespace IceImpact
