// The failure measures averaged over a length (doc/ice_model.md,
// "Non-local failure").

#include <ice_impact/solver/nonlocal_average.h>

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    void
    NonlocalAverage::reinit(const std::vector<Range> &averaged, const ElementArrays &elements,
                             const VectorType &layout, MPI_Comm communicator)
    {
      ranges.clear();
      for (const Range &r : averaged)
        if (r.length > 0)
          ranges.push_back(r);
      unsigned int n_bodies = 0;
      for (const Range &r : averaged)
        n_bodies = std::max(n_bodies, r.body + 1);
      n_bodies = Utilities::MPI::max(n_bodies, communicator);

      // Per body: Σ h_e, the number of elements and ℓ (the largest, should
      // two ranges of a body differ: they cannot, ℓ is the body's material's).
      std::vector<double> size_sum(n_bodies, 0.), count(n_bodies, 0.), length(n_bodies, 0.);
      for (const Range &r : ranges)
        {
          for (unsigned int e = r.begin; e < r.end; ++e)
            size_sum[r.body] += std::cbrt(elements.reference_volume[e]);
          count[r.body] += r.end - r.begin;
          length[r.body] = std::max(length[r.body], r.length);
        }
      Utilities::MPI::sum(size_sum, communicator, size_sum);
      Utilities::MPI::sum(count, communicator, count);
      Utilities::MPI::max(length, communicator, length);

      body_passes.assign(n_bodies, 0);
      body_mean_size.assign(n_bodies, 0.);
      for (unsigned int b = 0; b < n_bodies; ++b)
        if (length[b] > 0 && count[b] > 0)
          {
            const double h    = size_sum[b] / count[b];
            body_mean_size[b] = h;
            body_passes[b] = std::max(1u, static_cast<unsigned int>(std::lround(2. * length[b] * length[b] / (h * h))));
          }
      max_passes = body_passes.empty() ? 0 : *std::max_element(body_passes.begin(), body_passes.end());
      if (max_passes > 0)
        sums.reinit(layout);
    }


    void
    NonlocalAverage::average(ElementArrays &elements)
    {
      if (max_passes == 0)
        return;
      const std::size_t n_entries = sums.locally_owned_size() + sums.get_partitioner()->n_ghost_indices();
      // Σ V per node, the same in every pass (the active elements do not
      // change within one average): its inverse at component 1.
      const auto exchange = [&] {
        sums.compress(VectorOperation::add);
        sums.update_ghost_values();
      };
      // The active elements of each range, read once (a state is large).
      active.resize(ranges.size());
      for (unsigned int k = 0; k < ranges.size(); ++k)
        {
          active[k].clear();
          for (unsigned int e = ranges[k].begin; e < ranges[k].end; ++e)
            if (!elements.states[e].failed)
              active[k].push_back(e);
        }
      sums.zero_out_ghost_values();
      sums = 0.;
      for (unsigned int k = 0; k < ranges.size(); ++k)
        for (const unsigned int e : active[k])
          for (const unsigned int i : elements.nodes[e])
            sums.local_element(i + 1) += elements.reference_volume[e];
      exchange();
      double *const values = sums.begin();
      for (std::size_t i = 0; i < n_entries; i += 3)
        values[i + 1] = values[i + 1] > 0 ? 1. / values[i + 1] : 0.;

      for (unsigned int pass = 0; pass < max_passes; ++pass)
        {
          // Components 0 and 2 gather Σ V p and Σ V ε; component 1 keeps 1/Σ V.
          sums.zero_out_ghost_values();
          for (std::size_t i = 0; i < sums.locally_owned_size(); i += 3)
            values[i] = values[i + 2] = 0.;
          for (unsigned int k = 0; k < ranges.size(); ++k)
            if (pass < body_passes[ranges[k].body])
              for (const unsigned int e : active[k])
                {
                  const double V      = elements.reference_volume[e];
                  const double p      = V * elements.nonlocal_pressure[e];
                  const double strain = ranges[k].strain ? V * elements.nonlocal_strain[e] : 0.;
                  for (const unsigned int i : elements.nodes[e])
                    {
                      values[i] += p;
                      values[i + 2] += strain;
                    }
                }
          // compress() adds the ghost entries of components 0 and 2 to their
          // owners; component 1 is zero there after zero_out_ghost_values()
          // and so unchanged.
          exchange();
          for (std::size_t i = 0; i < n_entries; i += 3)
            {
              values[i] *= values[i + 1];
              values[i + 2] *= values[i + 1];
            }
          // Every node of an active element has its volume in Σ V.
          for (unsigned int k = 0; k < ranges.size(); ++k)
            if (pass < body_passes[ranges[k].body])
              for (const unsigned int e : active[k])
                {
                  double pressure = 0., strain = 0.;
                  for (const unsigned int i : elements.nodes[e])
                    {
                      pressure += values[i];
                      strain += values[i + 2];
                    }
                  elements.nonlocal_pressure[e] = pressure / 8.;
                  if (ranges[k].strain)
                    elements.nonlocal_strain[e] = strain / 8.;
                }
        }
    }
  } // namespace Solver
} // namespace IceImpact
