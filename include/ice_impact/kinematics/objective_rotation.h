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

    /** Rotation by @p angle [rad] about the unit vector @p axis (Rodrigues). */
    Tensor<2, 3>
    rotation_matrix(const Tensor<1, 3> &axis, const double angle);
  } // namespace Kinematics
} // namespace IceImpact
