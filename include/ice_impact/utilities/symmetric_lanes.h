#pragma once

// Symmetric 3x3 tensors as their 6 components in lanes (utilities/simd_lanes.h),
// shared by the element kernels, the damage of their elements and the J2 return.

#include <deal.II/base/config.h>

namespace IceImpact
{
  namespace SymmetricLanes
  {
    /** Component k of a SymmetricTensor<2, 3> is (i, j) = (row[k], column[k]). */
    constexpr unsigned int row[6]    = {0, 1, 2, 0, 0, 1};
    constexpr unsigned int column[6] = {0, 1, 2, 1, 2, 2};

    /**
     * σ:τ of two symmetric tensors stored as their 6 components, in the
     * order of deal.II's own contraction (off-diagonal part doubled
     * first), so that the one-lane kernel does the scalar arithmetic.
     */
    template <typename Number>
    DEAL_II_ALWAYS_INLINE inline Number
    contract(const Number (&a)[6], const Number (&b)[6])
    {
      Number sum = a[3] * b[3];
      sum += a[4] * b[4];
      sum += a[5] * b[5];
      sum += sum;
      sum += a[0] * b[0];
      sum += a[1] * b[1];
      sum += a[2] * b[2];
      return sum;
    }
  } // namespace SymmetricLanes
} // namespace IceImpact
