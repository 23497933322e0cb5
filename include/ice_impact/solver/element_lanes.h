#pragma once

#include <deal.II/base/config.h>

#include <experimental/simd>

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Several elements computed at once, one per SIMD lane: the number type
     * of the vectorised element kernels. The Debian deal.II is built
     * without vectorisation (its VectorizedArray has one lane), so the
     * kernels vectorise across elements themselves, with GCC's
     * std::experimental::simd (Parallelism TS 2). `double` is the one-lane
     * case: the same kernel source instantiated for it is the scalar
     * reference that the vectorised kernel is tested against.
     */
    using ElementLanes = std::experimental::native_simd<double>;

    /**
     * Lane count and lane access for double (one lane) and ElementLanes.
     * Everything here is forced inline: a lane group must stay in
     * registers, and GCC does not inline these into the large kernels by
     * itself.
     */
    template <typename Number>
    struct Lanes;

    template <>
    struct Lanes<double>
    {
      static constexpr unsigned int size = 1;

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
    struct Lanes<ElementLanes>
    {
      static constexpr unsigned int size = ElementLanes::size();

      DEAL_II_ALWAYS_INLINE static ElementLanes
      gather(const double *base, const unsigned int (&index)[size])
      {
        return ElementLanes([&](auto l) DEAL_II_ALWAYS_INLINE { return base[index[l]]; });
      }

      DEAL_II_ALWAYS_INLINE static ElementLanes
      load(const double (&values)[size])
      {
        return ElementLanes(values, std::experimental::element_aligned);
      }

      DEAL_II_ALWAYS_INLINE static void
      store(const ElementLanes &x, double (&values)[size])
      {
        x.copy_to(values, std::experimental::element_aligned);
      }

      DEAL_II_ALWAYS_INLINE static double
      get(const ElementLanes &x, const unsigned int l)
      {
        return x[l];
      }
    };

    /** Lane-wise square root, maximum and "a if condition else b". */
    DEAL_II_ALWAYS_INLINE inline double
    lane_sqrt(const double x)
    {
      return std::sqrt(x);
    }

    DEAL_II_ALWAYS_INLINE inline ElementLanes
    lane_sqrt(const ElementLanes &x)
    {
      return std::experimental::sqrt(x);
    }

    DEAL_II_ALWAYS_INLINE inline double
    lane_max(const double a, const double b)
    {
      return std::max(a, b);
    }

    DEAL_II_ALWAYS_INLINE inline ElementLanes
    lane_max(const ElementLanes &a, const ElementLanes &b)
    {
      return std::experimental::max(a, b);
    }

    /** @p value where @p x < 0, else 0. */
    DEAL_II_ALWAYS_INLINE inline double
    where_negative(const double x, const double value)
    {
      return x < 0 ? value : 0.;
    }

    DEAL_II_ALWAYS_INLINE inline ElementLanes
    where_negative(const ElementLanes &x, const ElementLanes &value)
    {
      ElementLanes result = 0.;
      std::experimental::where(x < 0., result) = value;
      return result;
    }
  } // namespace Solver
} // namespace IceImpact
