#include <deal.II/base/mpi.h>
#include <deal.II/base/partitioner.h>

#include <ice_impact/solver/selective_mass_scaling.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

namespace IceImpact
{
  namespace Solver
  {
    namespace
    {
      using dealii::types::global_dof_index;
      using Pair = SelectiveMassScaling::Pair;

      /** The connected groups of the nodes of @p pairs, as lists of pairs (union-find). */
      std::vector<std::vector<Pair>>
      connected_groups(const std::vector<Pair> &pairs)
      {
        std::map<global_dof_index, unsigned int> slot;
        for (const Pair &p : pairs)
          for (const global_dof_index node : {p.i, p.j})
            slot.emplace(node, slot.size());
        std::vector<unsigned int> parent(slot.size());
        std::iota(parent.begin(), parent.end(), 0u);
        const auto root = [&](unsigned int k) {
          while (parent[k] != k)
            k = parent[k] = parent[parent[k]];
          return k;
        };
        for (const Pair &p : pairs)
          parent[root(slot[p.i])] = root(slot[p.j]);
        std::map<unsigned int, unsigned int> group_of_root;
        std::vector<std::vector<Pair>>       groups;
        for (const Pair &p : pairs)
          {
            const auto [it, added] = group_of_root.emplace(root(slot[p.i]), groups.size());
            if (added)
              groups.emplace_back();
            groups[it->second].push_back(p);
          }
        return groups;
      }
    } // namespace


    void
    SelectiveMassScaling::reinit(const std::vector<Pair> &                           owned_pairs,
                                 const std::vector<Pair> &                           ghost_pairs,
                                 const std::vector<std::pair<unsigned int, double>> &prescribed,
                                 const VectorType &                                  mass)
    {
      local_groups.clear();
      joined_groups.clear();
      shared_owned_nodes.clear();
      counted_pairs.clear();
      lumped.reinit(mass);
      lumped = mass;
      prescribed_flag.reinit(mass);
      prescribed_value.reinit(mass);
      for (const auto &[i, value] : prescribed)
        {
          prescribed_flag.local_element(i)  = 1;
          prescribed_value.local_element(i) = value;
        }
      const auto &partitioner = *mass.get_partitioner();
      for (const Pair &p : owned_pairs)
        if (p.beta > 0)
          counted_pairs.push_back({static_cast<unsigned int>(partitioner.global_to_local(p.i)),
                                   static_cast<unsigned int>(partitioner.global_to_local(p.j)), p.beta});

      const std::vector<Pair> outgoing = split_off_local_groups(owned_pairs, ghost_pairs, partitioner);
      active_anywhere = dealii::Utilities::MPI::max((local_groups.empty() && outgoing.empty()) ? 0u : 1u,
                                                    mass.get_mpi_communicator()) > 0;
      join_shared_groups(outgoing, mass);
    }


    SelectiveMassScaling::Group
    SelectiveMassScaling::make_group(const std::vector<Pair> &                           pairs,
                                     const std::function<unsigned int(global_dof_index)> &index_of)
    {
      Group g;
      for (const Pair &p : pairs)
        for (const global_dof_index node : {p.i, p.j})
          if (std::find(g.nodes.begin(), g.nodes.end(), index_of(node)) == g.nodes.end())
            g.nodes.push_back(index_of(node));
      const auto position = [&](const global_dof_index node) {
        return static_cast<unsigned int>(std::find(g.nodes.begin(), g.nodes.end(), index_of(node)) -
                                         g.nodes.begin());
      };
      // A fibre shared by several cells: one pair with the sum of their β.
      std::map<std::pair<unsigned int, unsigned int>, double> fibre_beta;
      for (const Pair &p : pairs)
        fibre_beta[std::minmax(position(p.i), position(p.j))] += p.beta;
      for (const auto &[ij, beta] : fibre_beta)
        g.pairs.push_back({ij.first, ij.second, beta});
      return g;
    }


    std::vector<Pair>
    SelectiveMassScaling::split_off_local_groups(const std::vector<Pair> &owned_pairs,
                                                 const std::vector<Pair> &ghost_pairs,
                                                 const dealii::Utilities::MPI::Partitioner &partitioner)
    {
      std::vector<Pair> fibres;
      for (const Pair &p : owned_pairs)
        if (p.beta > 0)
          fibres.push_back(p);
      std::set<global_dof_index> reached_from_ghosts;
      for (const Pair &p : ghost_pairs)
        if (p.beta > 0)
          reached_from_ghosts.insert({p.i, p.j});
      const auto local = [&](const global_dof_index i) {
        return static_cast<unsigned int>(partitioner.global_to_local(i));
      };
      std::vector<Pair> outgoing;
      for (const std::vector<Pair> &group : connected_groups(fibres))
        {
          const bool alone = std::all_of(group.begin(), group.end(), [&](const Pair &p) {
            return partitioner.in_local_range(p.i) && partitioner.in_local_range(p.j) &&
                   reached_from_ghosts.count(p.i) == 0 && reached_from_ghosts.count(p.j) == 0;
          });
          if (alone)
            local_groups.push_back(make_group(group, local));
          else
            outgoing.insert(outgoing.end(), group.begin(), group.end());
        }
      return outgoing;
    }


    void
    SelectiveMassScaling::join_shared_groups(const std::vector<Pair> &outgoing, const VectorType &mass)
    {
      const MPI_Comm communicator = mass.get_mpi_communicator();
      const auto &   partitioner  = *mass.get_partitioner();
      // (Serial drivers use this class without initializing MPI.)
      const bool         with_mpi = dealii::Utilities::MPI::job_supports_mpi();
      const unsigned int n_ranks  = with_mpi ? dealii::Utilities::MPI::n_mpi_processes(communicator) : 1;
      const unsigned int rank     = with_mpi ? dealii::Utilities::MPI::this_mpi_process(communicator) : 0;
      std::vector<Pair>  everyone_sent;
      if (n_ranks > 1)
        {
          // As (i, j, β) triples of doubles: DoF indices are exact in them.
          std::vector<double> flat;
          for (const Pair &p : outgoing)
            flat.insert(flat.end(), {double(p.i), double(p.j), p.beta});
          for (const std::vector<double> &sent : dealii::Utilities::MPI::all_gather(communicator, flat))
            for (std::size_t k = 0; k + 2 < sent.size(); k += 3)
              everyone_sent.push_back(
                {global_dof_index(sent[k]), global_dof_index(sent[k + 1]), sent[k + 2]});
        }
      else
        everyone_sent = outgoing;
      joined_anywhere = dealii::Utilities::MPI::max(everyone_sent.empty() ? 0u : 1u, communicator) > 0;
      if (!joined_anywhere)
        return;
      const std::vector<global_dof_index> range_ends = dealii::Utilities::MPI::all_gather(
        communicator, static_cast<global_dof_index>(partitioner.local_range().second));
      const auto owner = [&](const global_dof_index i) {
        return static_cast<unsigned int>(std::upper_bound(range_ends.begin(), range_ends.end(), i) -
                                         range_ends.begin());
      };
      std::vector<std::vector<Pair>> solved_here;
      dealii::IndexSet               ghosts(mass.size());
      std::set<unsigned int>         shared;
      for (std::vector<Pair> &group : connected_groups(everyone_sent))
        {
          global_dof_index lowest = group.front().i;
          for (const Pair &p : group)
            lowest = std::min({lowest, p.i, p.j});
          for (const Pair &p : group)
            for (const global_dof_index node : {p.i, p.j})
              if (partitioner.in_local_range(node))
                shared.insert(static_cast<unsigned int>(partitioner.global_to_local(node)));
          if (owner(lowest) != rank)
            continue;
          for (const Pair &p : group)
            for (const global_dof_index node : {p.i, p.j})
              if (!partitioner.in_local_range(node))
                ghosts.add_range(node, node + 3);
          solved_here.push_back(std::move(group));
        }
      shared_owned_nodes.assign(shared.begin(), shared.end());
      ghosts.compress();
      const auto joined = std::make_shared<dealii::Utilities::MPI::Partitioner>(
        partitioner.locally_owned_range(), ghosts, communicator);
      for (VectorType *v : {&joined_lumped, &joined_flag, &joined_value, &joined_force, &joined_velocity,
                            &joined_correction})
        v->reinit(joined);
      for (const unsigned int i : shared_owned_nodes)
        for (unsigned int c = 0; c < 3; ++c)
          {
            joined_lumped.local_element(i + c) = lumped.local_element(i + c);
            joined_flag.local_element(i + c)   = prescribed_flag.local_element(i + c);
            joined_value.local_element(i + c)  = prescribed_value.local_element(i + c);
          }
      for (VectorType *v : {&joined_lumped, &joined_flag, &joined_value})
        v->update_ghost_values();
      for (const std::vector<Pair> &group : solved_here)
        joined_groups.push_back(make_group(group, [&](const global_dof_index i) {
          return static_cast<unsigned int>(joined->global_to_local(i));
        }));
    }


    const std::vector<double> &
    SelectiveMassScaling::solve(const Group &g, const unsigned int c, const VectorType &lumped_mass,
                                const VectorType &flag, const VectorType &value,
                                const VectorType &velocity, const VectorType &force,
                                const double dt_mean)
    {
      const unsigned int n = g.nodes.size();
      pair_force.resize(g.pairs.size());
      // One free fibre (a plate cell's, most groups): in closed form,
      // β (a_1 - a_2) = β (m_2 f_1 - m_1 f_2) / (m_1 m_2 + β (m_1 + m_2)).
      if (n == 2 && g.pairs.size() == 1)
        {
          const unsigned int i = g.nodes[g.pairs[0].i] + c, j = g.nodes[g.pairs[0].j] + c;
          if (flag.local_element(i) == 0 && flag.local_element(j) == 0)
            {
              const double m1 = lumped_mass.local_element(i), m2 = lumped_mass.local_element(j);
              const double beta = g.pairs[0].beta;
              pair_force[0] = beta * (m2 * force.local_element(i) - m1 * force.local_element(j)) /
                              (m1 * m2 + beta * (m1 + m2));
              return pair_force;
            }
        }
      matrix.assign(n * n, 0.);
      rhs.resize(n);
      for (unsigned int k = 0; k < n; ++k)
        {
          matrix[k * n + k] = lumped_mass.local_element(g.nodes[k] + c);
          rhs[k]            = force.local_element(g.nodes[k] + c);
        }
      for (const GroupPair &p : g.pairs)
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
          if (flag.local_element(i) == 0)
            continue;
          const double a = (value.local_element(i) - velocity.local_element(i)) / dt_mean;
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
      for (unsigned int k = 0; k < g.pairs.size(); ++k)
        pair_force[k] = g.pairs[k].beta * (rhs[g.pairs[k].i] - rhs[g.pairs[k].j]);
      return pair_force;
    }


    void
    SelectiveMassScaling::effective_force(VectorType &force, const VectorType &velocity,
                                          const double dt_mean)
    {
      force.update_ghost_values();
      old_differences.resize(3 * counted_pairs.size());
      for (unsigned int k = 0; k < counted_pairs.size(); ++k)
        for (unsigned int c = 0; c < 3; ++c)
          old_differences[3 * k + c] = velocity.local_element(counted_pairs[k].i + c) -
                                       velocity.local_element(counted_pairs[k].j + c);
      // f - (M_s - M) a, (M_s - M) a = Σ_pairs β (a_i - a_j)(e_i - e_j).
      for (const Group &g : local_groups)
        for (unsigned int c = 0; c < 3; ++c)
          {
            const std::vector<double> &f =
              solve(g, c, lumped, prescribed_flag, prescribed_value, velocity, force, dt_mean);
            for (unsigned int k = 0; k < g.pairs.size(); ++k)
              {
                force.local_element(g.nodes[g.pairs[k].i] + c) -= f[k];
                force.local_element(g.nodes[g.pairs[k].j] + c) += f[k];
              }
          }
      if (!joined_anywhere)
        return;
      for (const unsigned int i : shared_owned_nodes)
        for (unsigned int c = 0; c < 3; ++c)
          {
            joined_force.local_element(i + c)    = force.local_element(i + c);
            joined_velocity.local_element(i + c) = velocity.local_element(i + c);
          }
      joined_force.update_ghost_values();
      joined_velocity.update_ghost_values();
      // joined_correction is zero here: reinit() made it so, compress()
      // zeroes its ghosts and the loop below its owned entries.
      for (const Group &g : joined_groups)
        for (unsigned int c = 0; c < 3; ++c)
          {
            const std::vector<double> &f = solve(g, c, joined_lumped, joined_flag, joined_value,
                                                 joined_velocity, joined_force, dt_mean);
            for (unsigned int k = 0; k < g.pairs.size(); ++k)
              {
                joined_correction.local_element(g.nodes[g.pairs[k].i] + c) += f[k];
                joined_correction.local_element(g.nodes[g.pairs[k].j] + c) -= f[k];
              }
          }
      joined_correction.compress(dealii::VectorOperation::add);
      for (const unsigned int i : shared_owned_nodes)
        for (unsigned int c = 0; c < 3; ++c)
          {
            force.local_element(i + c) -= joined_correction.local_element(i + c);
            joined_correction.local_element(i + c) = 0;
          }
    }


    double
    SelectiveMassScaling::kinetic_energy(const VectorType &v) const
    {
      double sum = 0;
      for (const GroupPair &p : counted_pairs)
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
