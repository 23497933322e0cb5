#include <ice_impact/solver/subcycling.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace IceImpact
{
  namespace Solver
  {
    namespace
    {
      /** Owned and ghost entries of @p v. */
      std::size_t
      n_local_entries(const dealii::LinearAlgebra::distributed::Vector<double> &v)
      {
        return v.locally_owned_size() + v.get_partitioner()->n_ghost_indices();
      }

      bool
      updated_in(const unsigned int rate, const unsigned int step)
      {
        return (step + 1) % rate == 0;
      }
    } // namespace


    void
    Subcycling::configure(const bool enabled, const unsigned int largest_ratio, const unsigned int n_parts)
    {
      on      = enabled && largest_ratio > 1;
      largest = on ? largest_ratio : 1;
      rates.assign(n_parts, 1);
      planned.assign(n_parts, 1);
      const unsigned int n_rates = on ? slot(largest) + 1 : 0;
      intervals.assign(n_rates, 0.);
      last_displacement.resize(n_rates);
    }


    unsigned int
    Subcycling::slot(const unsigned int rate)
    {
      unsigned int k = 0;
      while ((2u << k) < rate)
        ++k;
      return k;
    }


    std::vector<Subcycling::VectorType *>
    Subcycling::nodal_vectors()
    {
      std::vector<VectorType *> vectors;
      for (VectorType &v : last_displacement)
        vectors.push_back(&v);
      return vectors;
    }


    void
    Subcycling::reinit(const VectorType &force)
    {
      if (!on)
        return;
      mean_velocity.reinit(force);
      impulse_force.reinit(force);
    }


    void
    Subcycling::plan_rates(const std::vector<double> &part_steps, const double time_step, const bool immediately)
    {
      if (!on)
        return;
      for (unsigned int p = 0; p < rates.size(); ++p)
        {
          unsigned int r = 1;
          while (2 * r <= largest && 2 * r * 1.05 * time_step <= part_steps[p])
            r *= 2;
          planned[p] = r;
          if (immediately)
            rates[p] = r;
        }
    }


    bool
    Subcycling::in_use(const unsigned int rate) const
    {
      for (unsigned int p = 0; p < rates.size(); ++p)
        if (rates[p] == rate || planned[p] == rate)
          return true;
      return false;
    }


    bool
    Subcycling::time_step_may_change(const unsigned int step) const
    {
      for (unsigned int r = 2; r <= largest; r *= 2)
        if (updated_in(r, step) && in_use(r))
          return false;
      return true;
    }


    bool
    Subcycling::updated(const unsigned int rate, const unsigned int step) const
    {
      return updated_in(rate, step) && std::find(rates.begin(), rates.end(), rate) != rates.end();
    }


    void
    Subcycling::begin_step(const double time_step)
    {
      for (double &t : intervals)
        t += time_step;
    }


    double
    Subcycling::interval(const unsigned int rate) const
    {
      return intervals[slot(rate)];
    }


    NodalView
    Subcycling::view(const unsigned int rate, const VectorType &reference_position, const VectorType &displacement)
    {
      const double        T    = interval(rate);
      const VectorType &  last = last_displacement[slot(rate)];
      const std::size_t   n    = n_local_entries(displacement);
      const double *      u    = displacement.begin();
      const double *      u0   = last.begin();
      double *            v    = mean_velocity.begin();
      for (std::size_t i = 0; i < n; ++i)
        v[i] = (u[i] - u0[i]) / T;
      impulse_force = 0.;
      return {reference_position.begin(), displacement.begin(), mean_velocity.begin(), impulse_force.begin()};
    }


    void
    Subcycling::add_impulse(const unsigned int rate, const double time_step, VectorType &force)
    {
      impulse_force.compress(dealii::VectorOperation::add);
      force.add(interval(rate) / time_step, impulse_force);
    }


    void
    Subcycling::end_step(const unsigned int step, const VectorType &displacement)
    {
      if (!on)
        return;
      const std::size_t n = n_local_entries(displacement);
      for (unsigned int r = 2; r <= largest; r *= 2)
        if (updated_in(r, step))
          {
            intervals[slot(r)] = 0;
            // Only a rate some part has or will take needs its start.
            if (in_use(r))
              std::copy(displacement.begin(), displacement.begin() + n, last_displacement[slot(r)].begin());
          }
      // A part changes rate only where both its rates start a new interval.
      for (unsigned int p = 0; p < rates.size(); ++p)
        if (planned[p] != rates[p] && updated_in(std::max(planned[p], rates[p]), step))
          rates[p] = planned[p];
    }


    std::string
    Subcycling::describe(const std::vector<std::string> &part_names) const
    {
      std::ostringstream s;
      for (unsigned int p = 0; p < rates.size(); ++p)
        if (rate(p) > 1)
          s << (s.tellp() > 0 ? ", " : "") << "'" << part_names[p] << "' every " << rates[p] << " steps";
      return s.str();
    }


    std::vector<double>
    Subcycling::state() const
    {
      std::vector<double> values(rates.begin(), rates.end());
      values.insert(values.end(), planned.begin(), planned.end());
      values.insert(values.end(), intervals.begin(), intervals.end());
      return values;
    }


    void
    Subcycling::load_state(const std::vector<double> &values)
    {
      const std::size_t n = rates.size();
      for (std::size_t p = 0; p < n; ++p)
        {
          rates[p]   = static_cast<unsigned int>(values[p]);
          planned[p] = static_cast<unsigned int>(values[n + p]);
        }
      for (std::size_t k = 0; k < intervals.size(); ++k)
        intervals[k] = values[2 * n + k];
    }
  } // namespace Solver
} // namespace IceImpact
