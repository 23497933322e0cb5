#include <deal.II/base/mpi.h>

#include <ice_impact/solver/selective_mass_scaling.h>

#include <algorithm>
#include <map>
#include <numeric>

namespace IceImpact
{
  namespace Solver
  {
    void
    SelectiveMassScaling::reinit(const std::vector<Pair> &                           cell_pairs,
                                 const std::vector<std::pair<unsigned int, double>> &prescribed,
                                 const VectorType &                                  mass)
    {
      groups.clear();
      counted_pairs.clear();
      lumped.reinit(mass);
      lumped = mass;
      lumped.update_ghost_values();
      prescribed_flag.reinit(mass);
      prescribed_value.reinit(mass);
      for (const auto &[i, value] : prescribed)
        {
          prescribed_flag.local_element(i)  = 1;
          prescribed_value.local_element(i) = value;
        }
      prescribed_flag.update_ghost_values();
      prescribed_value.update_ghost_values();

      // A fibre shared by several cells: one pair with the sum of their β.
      std::map<std::pair<unsigned int, unsigned int>, double> fibres;
      for (const Pair &p : cell_pairs)
        if (p.beta > 0)
          fibres[{std::min(p.i, p.j), std::max(p.i, p.j)}] += p.beta;

      // Connected groups of nodes (union-find).
      std::map<unsigned int, unsigned int> slot;
      for (const auto &[ij, beta] : fibres)
        for (const unsigned int node : {ij.first, ij.second})
          slot.emplace(node, slot.size());
      std::vector<unsigned int> parent(slot.size());
      std::iota(parent.begin(), parent.end(), 0u);
      const auto root = [&](unsigned int k) {
        while (parent[k] != k)
          k = parent[k] = parent[parent[k]];
        return k;
      };
      for (const auto &[ij, beta] : fibres)
        parent[root(slot[ij.first])] = root(slot[ij.second]);

      const unsigned int                 n_owned = mass.locally_owned_size();
      std::map<unsigned int, unsigned int> group_of_root;
      std::vector<Group>                   all;
      for (const auto &[node, k] : slot)
        {
          const auto [it, added] = group_of_root.emplace(root(k), all.size());
          if (added)
            all.emplace_back();
          all[it->second].nodes.push_back(node);
        }
      for (const auto &[ij, beta] : fibres)
        {
          Group &g = all[group_of_root[root(slot[ij.first])]];
          const auto index = [&](const unsigned int node) {
            return static_cast<unsigned int>(std::find(g.nodes.begin(), g.nodes.end(), node) -
                                             g.nodes.begin());
          };
          g.pairs.push_back({index(ij.first), index(ij.second), beta});
          if (ij.first < n_owned)
            counted_pairs.push_back({ij.first, ij.second, beta});
        }
      // This rank solves the groups with an owned node.
      for (Group &g : all)
        if (std::any_of(g.nodes.begin(), g.nodes.end(), [&](const unsigned int i) { return i < n_owned; }))
          groups.push_back(std::move(g));
      active_anywhere =
        dealii::Utilities::MPI::max(groups.empty() ? 0u : 1u, mass.get_mpi_communicator()) > 0;
    }


    void
    SelectiveMassScaling::effective_force(VectorType &force, const VectorType &velocity,
                                          const double dt_mean)
    {
      force.update_ghost_values();
      const unsigned int n_owned = force.locally_owned_size();
      old_differences.resize(3 * counted_pairs.size());
      for (unsigned int k = 0; k < counted_pairs.size(); ++k)
        for (unsigned int c = 0; c < 3; ++c)
          old_differences[3 * k + c] = velocity.local_element(counted_pairs[k].i + c) -
                                       velocity.local_element(counted_pairs[k].j + c);
      for (const Group &g : groups)
        {
          const unsigned int n = g.nodes.size();
          matrix.resize(n * n);
          rhs.resize(n);
          for (unsigned int c = 0; c < 3; ++c)
            {
              std::fill(matrix.begin(), matrix.end(), 0.);
              for (unsigned int k = 0; k < n; ++k)
                {
                  matrix[k * n + k] = lumped.local_element(g.nodes[k] + c);
                  rhs[k]            = force.local_element(g.nodes[k] + c);
                }
              for (const Pair &p : g.pairs)
                {
                  matrix[p.i * n + p.i] += p.beta;
                  matrix[p.j * n + p.j] += p.beta;
                  matrix[p.i * n + p.j] -= p.beta;
                  matrix[p.j * n + p.i] -= p.beta;
                }
              // Prescribed components: known accelerations, moved to the right.
              for (unsigned int k = 0; k < n; ++k)
                {
                  const unsigned int i = g.nodes[k] + c;
                  if (prescribed_flag.local_element(i) == 0)
                    continue;
                  const double a =
                    (prescribed_value.local_element(i) - velocity.local_element(i)) / dt_mean;
                  for (unsigned int r = 0; r < n; ++r)
                    {
                      rhs[r] -= matrix[r * n + k] * a;
                      matrix[r * n + k] = matrix[k * n + r] = 0;
                    }
                  matrix[k * n + k] = 1;
                  rhs[k]            = a;
                }
              // Gaussian elimination (symmetric positive definite, tiny).
              for (unsigned int k = 0; k < n; ++k)
                for (unsigned int r = k + 1; r < n; ++r)
                  {
                    const double factor = matrix[r * n + k] / matrix[k * n + k];
                    if (factor == 0)
                      continue;
                    for (unsigned int q = k; q < n; ++q)
                      matrix[r * n + q] -= factor * matrix[k * n + q];
                    rhs[r] -= factor * rhs[k];
                  }
              for (unsigned int k = n; k-- > 0;)
                {
                  for (unsigned int q = k + 1; q < n; ++q)
                    rhs[k] -= matrix[k * n + q] * rhs[q];
                  rhs[k] /= matrix[k * n + k];
                }
              // f - (M_s - M) a on the owned nodes (rhs now holds a).
              for (const Pair &p : g.pairs)
                {
                  const double f = p.beta * (rhs[p.i] - rhs[p.j]);
                  if (g.nodes[p.i] < n_owned)
                    force.local_element(g.nodes[p.i] + c) -= f;
                  if (g.nodes[p.j] < n_owned)
                    force.local_element(g.nodes[p.j] + c) += f;
                }
            }
        }
    }


    double
    SelectiveMassScaling::kinetic_energy(const VectorType &v) const
    {
      double sum = 0;
      for (const Pair &p : counted_pairs)
        for (unsigned int c = 0; c < 3; ++c)
          {
            const double d = v.local_element(p.i + c) - v.local_element(p.j + c);
            sum += 0.5 * p.beta * d * d;
          }
      return sum;
    }


    double
    SelectiveMassScaling::kinetic_product(const VectorType &v_new) const
    {
      double sum = 0;
      for (unsigned int k = 0; k < counted_pairs.size(); ++k)
        for (unsigned int c = 0; c < 3; ++c)
          sum += 0.5 * counted_pairs[k].beta * old_differences[3 * k + c] *
                 (v_new.local_element(counted_pairs[k].i + c) -
                  v_new.local_element(counted_pairs[k].j + c));
      return sum;
    }
  } // namespace Solver
} // namespace IceImpact
