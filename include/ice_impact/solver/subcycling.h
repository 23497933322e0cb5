#pragma once

#include <deal.II/lac/la_parallel_vector.h>

#include <ice_impact/solver/element_kernel.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Multi-rate time stepping (doc/formulation.md, "Multi-rate time
     * stepping"): the elements of a part whose stable step is at least
     * r = 2, 4, ... times the run's step Δt compute their forces only every
     * r-th step, from the motion of their nodes since their last update,
     * and give their nodes the impulse of the whole interval T (the sum of
     * the r steps) at once; every node still moves every step with its
     * current velocity, and every other force (the faster parts, contact,
     * loads) acts every step. This is the asynchronous variational
     * integrator of Lew, Marsden, Ortiz & West (2003) with integer step
     * ratios: each element's impulses sum to zero, so momentum is exact, and
     * the scheme is variational, so energy shows no drift.
     *
     * A part of rate r is updated in the steps n with (n + 1) mod r = 0
     * (n counted from 0), so that all rates dividing r are updated then
     * too. A part changes its rate only in such a step of both rates, and
     * the run's step only changes in steps where no rate above 1 is
     * updated, so that T is the sum of the steps of the interval.
     */
    class Subcycling
    {
    public:
      using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

      /** Off, or on with rates up to @p largest_ratio (a power of 2) for @p n_parts parts. */
      void
      configure(const bool enabled, const unsigned int largest_ratio, const unsigned int n_parts);

      bool
      enabled() const
      {
        return on;
      }

      /**
       * The displacement at the last update of each rate above 1: nodal
       * vectors that travel with the cells (erosion, migration, checkpoint);
       * none when off.
       */
      std::vector<VectorType *>
      nodal_vectors();

      /** Lay the work vectors out like @p force (after the DoFs changed). */
      void
      reinit(const VectorType &force);

      /**
       * The rate of part @p part: its elements are updated every rate-th
       * step; those that share a node with another part (@p junction) take
       * the least rate of the parts that meet there. A slow element on a
       * node that fast elements move every step is driven at the fast
       * elements' frequencies, and its impulses every r steps then excite
       * them (the resonance of Fong, Darve & Lew 2008): measured on a bar
       * at rate 4 next to a mesh 4.4 times finer, the energy grew tenfold
       * in 20 transits, and with this one layer of elements it stays within
       * 0.05 % (doc/formulation.md, "Multi-rate time stepping").
       */
      unsigned int
      rate(const unsigned int part, const bool junction = false) const
      {
        if (!on)
          return 1;
        if (!junction)
          return rates[part];
        unsigned int r = rates[part];
        for (unsigned int q = 0; q < rates.size(); ++q)
          if (q != part && (q >= 64 || (adjacent[part] >> q) & 1))
            r = std::min(r, rates[q]);
        return r;
      }

      /** Which parts share nodes with each part (bit q of entry p), for rate(). */
      void
      set_adjacent_parts(const std::vector<std::uint64_t> &adjacent_parts)
      {
        adjacent = adjacent_parts;
        adjacent.resize(rates.size(), ~std::uint64_t(0));
      }

      /**
       * From each part's stable step (times 'Time/Subcycling safety factor'
       * and the bulk viscosity's factor; ∞ for a part without deformable
       * elements) and the run's step: the rate each part takes at its next
       * change (the largest power of 2 ≤ step / (1.05 Δt), the 5 % the
       * run's step may grow by between estimates), at most the largest
       * ratio. At setup (@p immediately) the rates apply at once.
       */
      void
      plan_rates(const std::vector<double> &part_steps, const double time_step, const bool immediately);

      /** Whether some part has a rate above 1. */
      bool
      subcycles_any() const
      {
        return on && *std::max_element(rates.begin(), rates.end()) > 1;
      }

      /** Whether the run's step may change after step @p step: no rate above 1 is updated in it. */
      bool
      time_step_may_change(const unsigned int step) const;

      /** The largest rate (1 when off): rates above 1 are the powers of 2 up to it. */
      unsigned int
      largest_rate() const
      {
        return largest;
      }

      /** Whether some part has rate @p rate and its interval ends in step @p step (no allocation: the time loop asks). */
      bool
      updated(const unsigned int rate, const unsigned int step) const;

      /** Add the step's length @p time_step to every rate's interval, at the start of a step. */
      void
      begin_step(const double time_step);

      /**
       * The interval T of rate @p rate (the steps since its last update,
       * this one included) and what its elements read: X, u^{n+1}, the mean
       * velocity (u^{n+1} - u_last) / T and, for their forces, a zeroed
       * buffer.
       */
      NodalView
      view(const unsigned int rate, const VectorType &reference_position, const VectorType &displacement);
      double
      interval(const unsigned int rate) const;

      /**
       * Add the forces of rate @p rate's elements in the buffer, summed over
       * the ranks, to @p force (owned entries) as the impulse of their
       * interval: times T / @p time_step, the step the velocity update
       * multiplies by.
       */
      void
      add_impulse(const unsigned int rate, const double time_step, VectorType &force);

      /**
       * End of step @p step: the updated rates start a new interval from
       * @p displacement, and the parts whose planned rate can start now
       * take it.
       */
      void
      end_step(const unsigned int step, const VectorType &displacement);

      /** "name every r steps" for the parts above rate 1, or empty. */
      std::string
      describe(const std::vector<std::string> &part_names) const;

      /** What a checkpoint keeps: the rates, the planned rates and the intervals. */
      std::vector<double>
      state() const;
      void
      load_state(const std::vector<double> &values);

    private:
      /** Index of rate 2^(k+1) in the per-rate arrays. */
      static unsigned int
      slot(const unsigned int rate);
      bool
      in_use(const unsigned int rate) const;

      bool                      on = false;
      unsigned int              largest = 1;
      std::vector<unsigned int> rates;   ///< per part
      std::vector<unsigned int> planned; ///< per part, taken at the next step that allows it
      std::vector<std::uint64_t> adjacent; ///< per part: the parts it shares nodes with
      std::vector<double>       intervals; ///< per rate 2, 4, ...: time since its last update
      std::vector<VectorType>   last_displacement; ///< per rate 2, 4, ...
      VectorType                mean_velocity, impulse_force;
    };
  } // namespace Solver
} // namespace IceImpact
