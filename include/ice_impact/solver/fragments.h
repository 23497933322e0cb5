#pragma once

#include <deal.II/lac/la_parallel_vector.h>

#include <array>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The small fragments of an eroding body (doc/formulation.md, "Small
     * spinning fragments"): the connected components of the elements that
     * @p candidate marks, two elements being connected when they share a
     * node (@p nodes: each element's first DoFs of its eight nodes, local
     * indices). Returns the elements of the components of at most
     * @p max_elements elements that lie wholly on this rank.
     *
     * @p node_count holds, at each node's first DoF (ghosts included), the
     * number of candidate elements at the node on all ranks. A component
     * with a node counted more often than by this rank's elements touches
     * another rank's and is left alone: each rank decides for its own
     * elements, and all ranks agree. A component with a node that @p held
     * marks (> 0 at its first DoF: a fixed, driven or symmetry node) is not
     * free and is left alone too.
     */
    std::vector<unsigned int>
    small_fragments(const std::vector<std::array<unsigned int, 8>> &         nodes,
                    const std::vector<bool> &                                candidate,
                    const dealii::LinearAlgebra::distributed::Vector<double> &node_count,
                    const dealii::LinearAlgebra::distributed::Vector<double> &held,
                    unsigned int                                             max_elements);
  } // namespace Solver
} // namespace IceImpact
