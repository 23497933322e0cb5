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
      /**
       * The nodes that the elements of some ranges touch, each with those
       * elements in the order the element loop meets them: a pass adds up
       * each node's sums from its list, in the same order as a loop over
       * the elements scattering to their nodes would, so the result is
       * that loop's to the last bit, without its read-modify-writes.
       */
      struct NodeTable
      {
        /** The table serves the passes p < passes (and ≥ the next table's). */
        unsigned int passes = 0;
        /** Per listed node: its entry in the nodal vector (component 0); the owned nodes first. */
        std::vector<unsigned int> entry;
        /** Per listed node: its first slot, and its live slots (elements fail). */
        std::vector<unsigned int> first, count;
        /** 2 × the index of each element of each listed node. */
        std::vector<unsigned int> slot;
        /** Per node (entry / 3): its place in the list, or `none`. */
        std::vector<unsigned int> listed_node;
        /** The owned nodes among the listed. */
        std::size_t n_owned = 0;
      };

      static constexpr unsigned int none = static_cast<unsigned int>(-1);

      /** Whether the elements of range k take part in pass @p pass. */
      bool
      in_pass(const unsigned int k, const unsigned int pass) const
      {
        return pass < body_passes[ranges[k].body];
      }

      /**
       * Bring the active elements and the node tables up to date with the
       * elements' failed flags; true if they changed on any rank. Collective.
       */
      bool
      update_active(const ElementArrays &elements);

      /** Build the node tables of the active elements. */
      void
      build_tables(const ElementArrays &elements);

      /** Σ V of the active elements at each node, inverted into component 2 of `sums`. Collective. */
      void
      update_volumes(const ElementArrays &elements);

      /** Components 0 and 1 of `sums` at the listed nodes [begin, end) of @p table, from `weights`. */
      void
      add_node_sums(const NodeTable &table, std::size_t begin, std::size_t end);

      /**
       * The mean of its nodes' averages for each element of @p list (of
       * range @p k): the next pass's weight, or after the range's last pass
       * its non-local measures.
       */
      void
      element_means(ElementArrays &elements, unsigned int k, unsigned int pass, const std::vector<unsigned int> &list);

      /** Remove element @p e of range @p k from the tables. */
      void
      remove_from_tables(unsigned int e, unsigned int k, const ElementArrays &elements);

      std::vector<Range>        ranges;
      std::vector<unsigned int> body_passes;
      std::vector<double>       body_mean_size;
      unsigned int              max_passes = 0;
      MPI_Comm                  communicator = MPI_COMM_SELF;
      /** Per node: Σ V p at component 0, Σ V ε at component 1, 1 / Σ V at component 2. */
      VectorType sums;
      /** The active elements of each range at the last average(); of them those with only owned nodes and the rest. */
      std::vector<std::vector<unsigned int>> active, interior, boundary;
      /** Whether `active` and the 1 / Σ V of `sums` hold (not before the first average after reinit()). */
      bool tables_valid = false;
      /** One per distinct number of passes among the bodies, most passes first. */
      std::vector<NodeTable> tables;
      /** Per element: V p at 2 e, V ε at 2 e + 1, of the pass's element values. */
      std::vector<double> weights;
      /** Scratch: the active elements of a range as the flags now say. */
      std::vector<unsigned int> now_active;
    };
  } // namespace Solver
} // namespace IceImpact
