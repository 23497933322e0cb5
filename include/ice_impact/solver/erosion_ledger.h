#pragma once

#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/time_settings.h>

#include <mpi.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * What erosion has done and when it acts next (doc/formulation.md,
     * "Erosion"): failed elements wait for the removal every 'Erosion/Removal
     * interval' steps; removed elements leave their cells "departed" until
     * the cells are compacted (switched to FE_Nothing) once 'Erosion/
     * Compaction fraction' of the elements has departed, or the ranks are
     * rebalanced when their work is out of balance ('Erosion/Repartition').
     *
     * The solver carries the removal out on its mesh; the ledger holds the
     * counts, the schedule and those two decisions, and what a checkpoint
     * keeps of them.
     */
    class ErosionLedger
    {
    public:
      /** With the 'Erosion' entries of @p settings. */
      explicit ErosionLedger(const TimeSettings &settings)
        : interval(settings.erosion_interval)
        , compaction_fraction(settings.compaction_fraction)
        , repartition(settings.repartition)
        , repartition_imbalance(settings.repartition_imbalance)
      {}

      /** A step of the element kernels: the elements that failed in it wait for removal. */
      void
      book_element_step(const KernelTotals &totals)
      {
        failed_not_removed += totals.newly_failed;
        failed_in_tension += totals.failed_in_tension;
      }

      /** Whether the step about to end is a removal step (the velocity update then keeps v^{n+½}). */
      bool
      removal_step_next() const
      {
        return steps_since_removal + 1 >= interval;
      }

      /**
       * At the end of a step: whether failed elements are removed now, which
       * is every 'Erosion/Removal interval' steps if any rank holds one
       * (collective on those steps).
       */
      bool
      removal_due(const MPI_Comm communicator);

      /** A failed element of @p mass leaves this rank's element arrays. */
      void
      book_departed_element(const double mass)
      {
        mass_eroded += mass;
      }

      /** @p n elements (global) failed as parts of small fragments ('Erosion/Fragment size limit'). */
      void
      book_fragment_failures(const unsigned int n)
      {
        fragment_elements_failed += n;
      }

      /** @p n_removed elements (global) left the arrays in this removal: their cells are departed. */
      void
      book_departures(const unsigned int n_removed)
      {
        departed_cells += n_removed;
      }

      /**
       * Whether the departed cells are compacted now, with
       * @p n_remaining elements left (global), or @p rebalance asks for it.
       */
      bool
      compaction_due(const unsigned int n_remaining, const bool rebalance) const
      {
        return rebalance || departed_cells >= compaction_fraction * n_remaining;
      }

      /**
       * Whether the ranks are rebalanced: the largest @p work of a rank (by
       * partition weight) exceeds the mean by more than 'Erosion/Repartition
       * imbalance' (collective).
       */
      bool
      rebalance_due(const double work, const MPI_Comm communicator) const;

      /**
       * After a removal of @p n_removed elements (global), with
       * @p deformable_left elements of deformable bodies left (global).
       */
      void
      book_removal(const unsigned int n_removed, const unsigned int deformable_left)
      {
        total_eroded += n_removed;
        failed_not_removed = 0;
        body_eroded        = deformable_left == 0;
      }

      /** The departed cells are gone from the mesh (compacted), or @p n are departed (a resume). */
      void
      set_departed_cells(const unsigned int n)
      {
        departed_cells = n;
      }

      /** Elements removed so far (global). */
      unsigned int
      n_eroded() const
      {
        return total_eroded;
      }
      /** Elements failed as parts of small fragments since setup or resume (global). */
      unsigned int
      n_fragment_elements_failed() const
      {
        return fragment_elements_failed;
      }
      /** Whether every element of the deformable bodies has failed. */
      bool
      whole_body_eroded() const
      {
        return body_eroded;
      }
      /** This rank's share of the elements failed by the tensile cut-off, and of the eroded mass. */
      unsigned int
      local_failed_in_tension() const
      {
        return failed_in_tension;
      }
      double
      local_eroded_mass() const
      {
        return mass_eroded;
      }

      /** The schedule and the global counts, as (name, value) rows of a checkpoint's text file. */
      std::vector<std::pair<std::string, double>>
      scalars() const;
      /** The inverse of scalars(): @p value of each name. */
      template <typename Lookup>
      void
      restore_scalars(const Lookup &value)
      {
        steps_since_removal = value("steps_since_removal");
        total_eroded        = value("total_eroded");
        body_eroded         = value("body_eroded") != 0;
      }
      /** This rank's shares (eroded mass, failed awaiting removal, failed in tension), in a checkpoint's order. */
      void
      save_shares(std::vector<double> &shares) const;
      /** The inverse of save_shares(), from @p shares at @p i (advanced past them). */
      void
      restore_shares(const std::vector<double> &shares, unsigned int &i);

    private:
      unsigned int        interval;
      double              compaction_fraction;
      bool                repartition;
      double              repartition_imbalance;
      unsigned int        steps_since_removal = 0;
      unsigned int        failed_not_removed  = 0;     ///< this rank's
      unsigned int        failed_in_tension   = 0;     ///< this rank's, all time
      unsigned int        departed_cells      = 0;     ///< global, since the last compaction
      unsigned int        total_eroded        = 0;     ///< global
      bool                body_eroded         = false; ///< every deformable element has failed
      double              mass_eroded         = 0;     ///< this rank's
      unsigned int        fragment_elements_failed = 0; ///< global, since setup or resume
    };
  } // namespace Solver
} // namespace IceImpact
