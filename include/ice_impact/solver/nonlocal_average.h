#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <ice_impact/solver/element_arrays.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The failure measures of the elements averaged over a length ℓ, for a
     * non-local failure criterion (doc/ice_model.md, "Non-local failure"):
     * elements.nonlocal_pressure and, where asked, elements.nonlocal_strain
     * are averaged in place.
     *
     * One pass takes the element values to the nodes, volume-weighted over
     * the elements that share each node, and back as the mean of the
     * element's eight nodes. On a uniform grid of spacing h that is, per
     * direction, the kernel [¼ ½ ¼] over neighbouring elements, of variance
     * h²/2; k passes have variance k h²/2, so k = round(2 ℓ² / h²) (at
     * least 1) averages with standard deviation ℓ in each direction. The
     * nodes carry the sums, so a pass crosses the ranks with one exchange
     * of the nodal vector, whatever ℓ is. Only active elements contribute;
     * an eroded element is no longer there to carry load.
     */
    class NonlocalAverage
    {
    public:
      using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

      /**
       * Elements [begin, end) of body @p body averaged over @p length ℓ;
       * their strain measure too if @p strain.
       */
      struct Range
      {
        unsigned int begin, end, body;
        double       length;
        bool         strain;
      };

      /**
       * Take the element ranges to average (those with ℓ > 0) and size the
       * nodal sums like @p layout (3 entries per node, elements.nodes
       * indexing component 0). The passes of each body follow from its
       * mean element size over all ranks. Collective.
       */
      void
      reinit(const std::vector<Range> &ranges, const ElementArrays &elements,
             const VectorType &layout, MPI_Comm communicator);

      /** Whether any element is averaged. Same on every rank. */
      bool
      empty() const
      {
        return max_passes == 0;
      }

      /** The ranges averaged, for filling in their local values. */
      const std::vector<Range> &
      averaged_ranges() const
      {
        return ranges;
      }

      /**
       * Replace elements.nonlocal_pressure (and nonlocal_strain of the
       * ranges that ask for it), holding each element's own value, with
       * its average. Collective.
       */
      void
      average(ElementArrays &elements);

      /** The mean element size h̄ = mean V^(1/3) of body @p body that set its passes (0: not averaged). */
      double
      mean_size_of(const unsigned int body) const
      {
        return body < body_mean_size.size() ? body_mean_size[body] : 0.;
      }

      /** The passes averaging the elements of body @p body (0: not averaged). */
      unsigned int
      passes_of(const unsigned int body) const
      {
        return body < body_passes.size() ? body_passes[body] : 0;
      }

    private:
      std::vector<Range>        ranges;
      std::vector<unsigned int> body_passes;
      std::vector<double>       body_mean_size;
      unsigned int              max_passes = 0;
      /** Per node: Σ V p at component 0, 1 / Σ V at component 1, Σ V ε at component 2. */
      VectorType sums;
      /** Scratch: the active elements of each range during average(). */
      std::vector<std::vector<unsigned int>> active;
    };
  } // namespace Solver
} // namespace IceImpact
