#pragma once

#include <deal.II/base/config.h>

#include <experimental/simd>

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  /**
   * Several elements or material points computed at once, one per SIMD
   * lane: the number type of the vectorised kernels. The Debian deal.II is
   * built without vectorisation (its VectorizedArray has one lane), so the
   * kernels vectorise across elements and points themselves, with GCC's
   * std::experimental::simd (Parallelism TS 2). `double` is the one-lane
   * case: the same kernel source instantiated for it is the scalar
   * reference that the vectorised kernel is tested against.
   */
  using SimdLanes = std::experimental::native_simd<double>;

  /**
   * Lane count, masks and lane access for double (one lane) and SimdLanes.
   * Everything here is forced inline: a lane group must stay in registers,
   * and GCC does not inline these into the large kernels by itself.
   */
  template <typename Number>
  struct Lanes;

  template <>
  struct Lanes<double>
  {
    static constexpr unsigned int size = 1;
    /** What a comparison of two Numbers gives. */
    using Mask = bool;

    /** The value whose lane l is base[index[l]]. */
    DEAL_II_ALWAYS_INLINE static double
    gather(const double *base, const unsigned int (&index)[1])
    {
      return base[index[0]];
    }

    /** The value whose lane l is values[l]. */
    DEAL_II_ALWAYS_INLINE static double
    load(const double (&values)[1])
    {
      return values[0];
    }

    /** values[l] = lane l of x. */
    DEAL_II_ALWAYS_INLINE static void
    store(const double x, double (&values)[1])
    {
      values[0] = x;
    }

    DEAL_II_ALWAYS_INLINE static double
    get(const double x, const unsigned int)
    {
      return x;
    }
  };

  template <>
  struct Lanes<SimdLanes>
  {
    static constexpr unsigned int size = SimdLanes::size();
    using Mask                         = SimdLanes::mask_type;

    DEAL_II_ALWAYS_INLINE static SimdLanes
    gather(const double *base, const unsigned int (&index)[size])
    {
      return SimdLanes([&](auto l) DEAL_II_ALWAYS_INLINE { return base[index[l]]; });
    }

    DEAL_II_ALWAYS_INLINE static SimdLanes
    load(const double (&values)[size])
    {
      return SimdLanes(values, std::experimental::element_aligned);
    }

    DEAL_II_ALWAYS_INLINE static void
    store(const SimdLanes &x, double (&values)[size])
    {
      x.copy_to(values, std::experimental::element_aligned);
    }

    DEAL_II_ALWAYS_INLINE static double
    get(const SimdLanes &x, const unsigned int l)
    {
      return x[l];
    }
  };

  /** Lane-wise square root, absolute value, maximum and finiteness. */
  DEAL_II_ALWAYS_INLINE inline double
  lane_sqrt(const double x)
  {
    return std::sqrt(x);
  }

  DEAL_II_ALWAYS_INLINE inline SimdLanes
  lane_sqrt(const SimdLanes &x)
  {
    return std::experimental::sqrt(x);
  }

  DEAL_II_ALWAYS_INLINE inline double
  lane_abs(const double x)
  {
    return std::abs(x);
  }

  DEAL_II_ALWAYS_INLINE inline SimdLanes
  lane_abs(const SimdLanes &x)
  {
    return std::experimental::abs(x);
  }

  DEAL_II_ALWAYS_INLINE inline double
  lane_max(const double a, const double b)
  {
    return std::max(a, b);
  }

  DEAL_II_ALWAYS_INLINE inline SimdLanes
  lane_max(const SimdLanes &a, const SimdLanes &b)
  {
    return std::experimental::max(a, b);
  }

  DEAL_II_ALWAYS_INLINE inline bool
  lane_isfinite(const double x)
  {
    return std::isfinite(x);
  }

  DEAL_II_ALWAYS_INLINE inline SimdLanes::mask_type
  lane_isfinite(const SimdLanes &x)
  {
    return std::experimental::isfinite(x);
  }

  /** Lane-wise "@p a where @p mask, else @p b". */
  DEAL_II_ALWAYS_INLINE inline double
  lane_select(const bool mask, const double a, const double b)
  {
    return mask ? a : b;
  }

  DEAL_II_ALWAYS_INLINE inline SimdLanes
  lane_select(const SimdLanes::mask_type &mask, const SimdLanes &a, const SimdLanes &b)
  {
    SimdLanes result = b;
    std::experimental::where(mask, result) = a;
    return result;
  }

  /** Lane @p l of a comparison's result. */
  DEAL_II_ALWAYS_INLINE inline bool
  lane_set(const bool mask, const unsigned int)
  {
    return mask;
  }

  DEAL_II_ALWAYS_INLINE inline bool
  lane_set(const SimdLanes::mask_type &mask, const unsigned int l)
  {
    return mask[l];
  }

  /** Whether every lane of @p mask is set. */
  DEAL_II_ALWAYS_INLINE inline bool
  all_lanes(const bool mask)
  {
    return mask;
  }

  DEAL_II_ALWAYS_INLINE inline bool
  all_lanes(const SimdLanes::mask_type &mask)
  {
    return std::experimental::all_of(mask);
  }

  /** Whether any lane of @p mask is set. */
  DEAL_II_ALWAYS_INLINE inline bool
  any_lane(const bool mask)
  {
    return mask;
  }

  DEAL_II_ALWAYS_INLINE inline bool
  any_lane(const SimdLanes::mask_type &mask)
  {
    return std::experimental::any_of(mask);
  }
} // namespace IceImpact
