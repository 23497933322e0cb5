#include <ice_impact/solver/fragments.h>

#include <algorithm>

namespace IceImpact
{
  namespace Solver
  {
    std::vector<unsigned int>
    small_fragments(const std::vector<std::array<unsigned int, 8>> &         nodes,
                    const std::vector<bool> &                                candidate,
                    const dealii::LinearAlgebra::distributed::Vector<double> &node_count,
                    const dealii::LinearAlgebra::distributed::Vector<double> &held,
                    const unsigned int                                       max_elements)
    {
      std::vector<unsigned int> result;
      if (max_elements == 0)
        return result;

      // Node -> candidate elements (CSR over the local DoF range, first
      // DoF of each node), and how many of them are this rank's.
      const unsigned int        n_dofs = node_count.locally_owned_size() +
                                  node_count.get_partitioner()->n_ghost_indices();
      std::vector<unsigned int> start(n_dofs + 1, 0);
      for (unsigned int e = 0; e < nodes.size(); ++e)
        if (candidate[e])
          for (const unsigned int i : nodes[e])
            ++start[i + 1];
      for (unsigned int i = 0; i < n_dofs; ++i)
        start[i + 1] += start[i];
      std::vector<unsigned int> at_node(start.back()), fill(start.begin(), start.end() - 1);
      for (unsigned int e = 0; e < nodes.size(); ++e)
        if (candidate[e])
          for (const unsigned int i : nodes[e])
            at_node[fill[i]++] = e;

      // Breadth-first search from each unvisited element over its whole
      // component (so that each element is decided once), noting whether
      // the component reaches a node that another rank's elements share or
      // a held node.
      std::vector<bool>         visited(nodes.size(), false);
      std::vector<unsigned int> component;
      for (unsigned int seed = 0; seed < nodes.size(); ++seed)
        {
          if (!candidate[seed] || visited[seed])
            continue;
          component.assign(1, seed);
          visited[seed] = true;
          bool small    = true;
          for (unsigned int k = 0; k < component.size(); ++k)
            for (const unsigned int i : nodes[component[k]])
              {
                const unsigned int local = start[i + 1] - start[i];
                if (node_count.local_element(i) > local + 0.5 || held.local_element(i) > 0.5)
                  small = false;
                for (unsigned int j = start[i]; j < start[i + 1]; ++j)
                  if (!visited[at_node[j]])
                    {
                      visited[at_node[j]] = true;
                      component.push_back(at_node[j]);
                    }
              }
          // The whole component is visited either way, so each element is
          // decided once; only small ones wholly on this rank are listed.
          if (small && component.size() <= max_elements)
            result.insert(result.end(), component.begin(), component.end());
        }
      std::sort(result.begin(), result.end());
      return result;
    }
  } // namespace Solver
} // namespace IceImpact
