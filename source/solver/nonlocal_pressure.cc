// The element pressure averaged over a length (doc/ice_model.md,
// "Non-local tension").

#include <ice_impact/solver/nonlocal_pressure.h>

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    void
    NonlocalPressure::reinit(const std::vector<Range> &averaged, const ElementArrays &elements,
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
      for (unsigned int b = 0; b < n_bodies; ++b)
        if (length[b] > 0 && count[b] > 0)
          {
            const double h = size_sum[b] / count[b];
            body_passes[b] = std::max(1u, static_cast<unsigned int>(std::lround(2. * length[b] * length[b] / (h * h))));
          }
      max_passes = body_passes.empty() ? 0 : *std::max_element(body_passes.begin(), body_passes.end());
      if (max_passes > 0)
        sums.reinit(layout);
    }


    void
    NonlocalPressure::compute(ElementArrays &elements)
    {
      if (max_passes == 0)
        return;
      // The pressure each element acts with: a fading element's released
      // tension is gone (element_kernel.cc, apply_fade).
      for (const Range &r : ranges)
        for (unsigned int e = r.begin; e < r.end; ++e)
          {
            const double p = Material::pressure(elements.states[e].stress);
            const double d = elements.fade[e];
            elements.nonlocal_pressure[e] = (1. - d) * p + d * std::max(p, 0.);
          }
      for (unsigned int pass = 0; pass < max_passes; ++pass)
        {
          sums.zero_out_ghost_values();
          sums = 0.;
          for (const Range &r : ranges)
            if (pass < body_passes[r.body])
              for (unsigned int e = r.begin; e < r.end; ++e)
                if (!elements.states[e].failed)
                  {
                    const double V = elements.reference_volume[e];
                    for (const unsigned int i : elements.nodes[e])
                      {
                        sums.local_element(i) += V * elements.nonlocal_pressure[e];
                        sums.local_element(i + 1) += V;
                      }
                  }
          sums.compress(VectorOperation::add);
          sums.update_ghost_values();
          for (const Range &r : ranges)
            if (pass < body_passes[r.body])
              for (unsigned int e = r.begin; e < r.end; ++e)
                if (!elements.states[e].failed)
                  {
                    // Every node of an active element has its volume in Σ V.
                    double mean = 0.;
                    for (const unsigned int i : elements.nodes[e])
                      mean += sums.local_element(i) / sums.local_element(i + 1);
                    elements.nonlocal_pressure[e] = mean / 8.;
                  }
        }
    }
  } // namespace Solver
} // namespace IceImpact
