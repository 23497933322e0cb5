// The failure measures averaged over a length (doc/ice_model.md,
// "Non-local failure").

#include <ice_impact/solver/nonlocal_average.h>

#include <algorithm>
#include <cmath>
#include <experimental/simd>
#include <functional>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    namespace
    {
      /** A node's or an element's pressure and strain measure, added up together. */
      using Pair = std::experimental::fixed_size_simd<double, 2>;
    } // namespace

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
      this->communicator = communicator;
      tables_valid       = false;
      tables.clear();
      if (max_passes > 0)
        sums.reinit(layout);
    }


    bool
    NonlocalAverage::update_active(const ElementArrays &elements)
    {
      bool changed = !tables_valid, rebuild = !tables_valid;
      active.resize(ranges.size());
      interior.resize(ranges.size());
      boundary.resize(ranges.size());
      for (unsigned int k = 0; k < ranges.size(); ++k)
        {
          // The failed flags, read once per average (a state is large).
          now_active.clear();
          for (unsigned int e = ranges[k].begin; e < ranges[k].end; ++e)
            if (!elements.states[e].failed)
              now_active.push_back(e);
          if (tables_valid && now_active == active[k])
            continue;
          changed = true;
          // Elements only fail between two reinit(): then each one that
          // failed leaves the lists of its nodes.
          if (!rebuild && std::includes(active[k].begin(), active[k].end(), now_active.begin(), now_active.end()))
            {
              auto still = now_active.begin();
              for (const unsigned int e : active[k])
                if (still != now_active.end() && *still == e)
                  ++still;
                else
                  remove_from_tables(e, k, elements);
            }
          else
            rebuild = true;
          active[k] = now_active;
          // The elements with a ghost node wait for the ghost values.
          const auto has_ghost = [&](const unsigned int e) {
            for (const unsigned int i : elements.nodes[e])
              if (i >= sums.locally_owned_size())
                return true;
            return false;
          };
          interior[k].clear();
          boundary[k].clear();
          for (const unsigned int e : active[k])
            (has_ghost(e) ? boundary[k] : interior[k]).push_back(e);
        }
      if (rebuild)
        build_tables(elements);
      tables_valid = true;
      return Utilities::MPI::max(changed ? 1u : 0u, communicator) > 0;
    }


    void
    NonlocalAverage::build_tables(const ElementArrays &elements)
    {
      weights.resize(2 * elements.size());
      const std::size_t n_nodes = (sums.locally_owned_size() + sums.get_partitioner()->n_ghost_indices()) / 3 + 1;

      std::vector<unsigned int> passes;
      for (const Range &r : ranges)
        passes.push_back(body_passes[r.body]);
      std::sort(passes.begin(), passes.end(), std::greater<unsigned int>());
      passes.erase(std::unique(passes.begin(), passes.end()), passes.end());

      tables.assign(passes.size(), NodeTable());
      std::vector<unsigned int> n_elements_of(n_nodes), first(n_nodes + 1), listed;
      for (unsigned int g = 0; g < passes.size(); ++g)
        {
          NodeTable &table = tables[g];
          table.passes     = passes[g];
          // Each node's elements in the order of the element loop.
          std::fill(n_elements_of.begin(), n_elements_of.end(), 0);
          for (unsigned int k = 0; k < ranges.size(); ++k)
            if (body_passes[ranges[k].body] >= table.passes)
              for (const unsigned int e : active[k])
                for (const unsigned int i : elements.nodes[e])
                  ++n_elements_of[i / 3];
          first[0] = 0;
          for (std::size_t n = 0; n < n_nodes; ++n)
            first[n + 1] = first[n] + n_elements_of[n];
          listed.resize(first[n_nodes]);
          std::fill(n_elements_of.begin(), n_elements_of.end(), 0);
          std::vector<unsigned int> entry_of(n_nodes, none);
          for (unsigned int k = 0; k < ranges.size(); ++k)
            if (body_passes[ranges[k].body] >= table.passes)
              for (const unsigned int e : active[k])
                for (const unsigned int i : elements.nodes[e])
                  {
                    listed[first[i / 3] + n_elements_of[i / 3]++] = e;
                    entry_of[i / 3]                               = i;
                  }
          table.entry.clear();
          table.n_owned = 0;
          table.first.assign(1, 0);
          table.count.clear();
          table.slot.clear();
          table.listed_node.assign(n_nodes, none);
          for (std::size_t n = 0; n < n_nodes; ++n)
            if (n_elements_of[n] > 0)
              {
                table.listed_node[n] = table.entry.size();
                table.entry.push_back(entry_of[n]);
                table.count.push_back(n_elements_of[n]);
                for (unsigned int s = 0; s < n_elements_of[n]; ++s)
                  table.slot.push_back(2 * listed[first[n] + s]);
                table.first.push_back(table.slot.size());
                if (entry_of[n] < sums.locally_owned_size())
                  table.n_owned = table.entry.size();
              }
        }
    }


    void
    NonlocalAverage::remove_from_tables(const unsigned int e, const unsigned int k, const ElementArrays &elements)
    {
      for (NodeTable &table : tables)
        if (body_passes[ranges[k].body] >= table.passes)
          for (const unsigned int i : elements.nodes[e])
            {
              // Its later elements move up a slot: the order of the sum stays.
              const unsigned int  n    = table.listed_node[i / 3];
              unsigned int *const slot = &table.slot[table.first[n]];
              unsigned int *const end  = slot + table.count[n];
              unsigned int *const at   = std::find(slot, end, 2 * e);
              Assert(at != end, dealii::ExcInternalError());
              std::copy(at + 1, end, at);
              --table.count[n];
            }
    }


    void
    NonlocalAverage::update_volumes(const ElementArrays &elements)
    {
      sums.zero_out_ghost_values();
      sums = 0.;
      for (unsigned int k = 0; k < ranges.size(); ++k)
        for (const unsigned int e : active[k])
          for (const unsigned int i : elements.nodes[e])
            sums.local_element(i + 2) += elements.reference_volume[e];
      sums.compress(VectorOperation::add);
      sums.update_ghost_values();
      double *const     values    = sums.begin();
      const std::size_t n_entries = sums.locally_owned_size() + sums.get_partitioner()->n_ghost_indices();
      for (std::size_t i = 0; i < n_entries; i += 3)
        values[i + 2] = values[i + 2] > 0 ? 1. / values[i + 2] : 0.;
    }


    void
    NonlocalAverage::add_node_sums(const NodeTable &table, const std::size_t begin, const std::size_t end)
    {
      double *const values = sums.begin();
      for (std::size_t n = begin; n < end; ++n)
        {
          Pair                      sum  = 0.;
          const unsigned int *const slot = &table.slot[table.first[n]];
          for (unsigned int s = 0; s < table.count[n]; ++s)
            sum += Pair(&weights[slot[s]], std::experimental::element_aligned);
          sum.copy_to(&values[table.entry[n]], std::experimental::element_aligned);
        }
    }


    void
    NonlocalAverage::element_means(ElementArrays &elements, const unsigned int k, const unsigned int pass,
                                   const std::vector<unsigned int> &list)
    {
      // Every node of an active element has its volume in Σ V. The
      // element's mean is the next pass's weight, or after its last pass
      // its average.
      const double *const values = sums.begin();
      const bool          last   = !in_pass(k, pass + 1);
      for (const unsigned int e : list)
        {
          Pair sum = 0.;
          for (const unsigned int i : elements.nodes[e])
            sum += Pair(&values[i], std::experimental::element_aligned);
          const double pressure = sum[0] / 8., strain = sum[1] / 8.;
          if (last)
            {
              elements.nonlocal_pressure[e] = pressure;
              if (ranges[k].strain)
                elements.nonlocal_strain[e] = strain;
            }
          else
            {
              const double V     = elements.reference_volume[e];
              weights[2 * e]     = V * pressure;
              weights[2 * e + 1] = ranges[k].strain ? V * strain : 0.;
            }
        }
    }


    void
    NonlocalAverage::average(ElementArrays &elements)
    {
      if (max_passes == 0)
        return;
      // Σ V per node, the same in every pass and every average until an
      // element fails: its inverse at component 2.
      if (update_active(elements))
        update_volumes(elements);
      for (unsigned int k = 0; k < ranges.size(); ++k)
        for (const unsigned int e : active[k])
          {
            const double V     = elements.reference_volume[e];
            weights[2 * e]     = V * elements.nonlocal_pressure[e];
            weights[2 * e + 1] = ranges[k].strain ? V * elements.nonlocal_strain[e] : 0.;
          }
      double *const     values  = sums.begin();
      const std::size_t n_owned = sums.locally_owned_size();
      for (unsigned int pass = 0; pass < max_passes; ++pass)
        {
          // Components 0 and 1 gather Σ V p and Σ V ε, node by node, the
          // ghost nodes first, so that their sums travel to their owners
          // while the owned nodes' are computed; component 2 keeps 1 / Σ V.
          // compress() adds the ghost entries of components 0 and 1 to
          // their owners; component 2 is zero there after
          // zero_out_ghost_values() and so unchanged. A rank may hold no
          // element of an averaged body, and no table.
          sums.zero_out_ghost_values();
          for (std::size_t i = 0; i < n_owned; i += 3)
            values[i] = values[i + 1] = 0.;
          unsigned int g = 0;
          while (g + 1 < tables.size() && pass >= tables[g + 1].passes)
            ++g;
          if (!tables.empty())
            add_node_sums(tables[g], tables[g].n_owned, tables[g].entry.size());
          sums.compress_start(0, VectorOperation::add);
          if (!tables.empty())
            add_node_sums(tables[g], 0, tables[g].n_owned);
          sums.compress_finish(VectorOperation::add);
          // The ghosts receive the owners' averages.
          for (std::size_t i = 0; i < n_owned; i += 3)
            {
              values[i] *= values[i + 2];
              values[i + 1] *= values[i + 2];
            }
          sums.update_ghost_values_start(0);
          for (unsigned int k = 0; k < ranges.size(); ++k)
            if (in_pass(k, pass))
              element_means(elements, k, pass, interior[k]);
          sums.update_ghost_values_finish();
          for (unsigned int k = 0; k < ranges.size(); ++k)
            if (in_pass(k, pass))
              element_means(elements, k, pass, boundary[k]);
        }
    }
  } // namespace Solver
} // namespace IceImpact
