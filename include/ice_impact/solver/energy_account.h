#pragma once

#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/energy_balance.h>

#include <mpi.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * This rank's share of the energy account (doc/formulation.md, "Energy
     * account"): the work terms booked step by step, the kinetic energy
     * product, and what each component and each contact interface holds,
     * and the global balance assembled from them and from the elements'
     * stored energies.
     *
     * A new energy term is a field of EnergyBalance, the booking that adds
     * to it, and its line in global() and terms(); the checkpoint saves and
     * restores everything terms() lists, so it cannot miss one.
     */
    class EnergyAccount
    {
    public:
      /** All terms zero, for @p n_parts components and @p n_interfaces contact interfaces. */
      void
      reset(const unsigned int n_parts, const unsigned int n_interfaces);

      /**
       * The kinetic energy at t = 0, which is also the first step's kinetic
       * energy product (v^{½} = v^0, doc/formulation.md).
       */
      void
      start(const double initial_kinetic);

      /** A step of the element kernels: their hourglass and viscosity work and the energy of elements that failed. */
      void
      book_element_step(const KernelTotals &totals)
      {
        local.hourglass += totals.hourglass_work;
        local.bulk_viscosity += totals.bulk_viscosity_work;
        local.eroded_internal += totals.eroded_internal;
      }

      /** Component @p part's share of a step's eroded internal energy (book_element_step() books the total). */
      void
      book_part_erosion(const unsigned int part, const double energy)
      {
        part_eroded_internal[part] += energy;
      }

      /**
       * An element of component @p part failed outside the kernels (as part
       * of a small fragment): its internal energy @p internal, which holds
       * its hourglass energy @p hourglass, moves to the eroded internal
       * energy, and the hourglass energy out of the active term.
       */
      void
      book_failed_element(const unsigned int part, const double internal, const double hourglass)
      {
        local.eroded_internal += internal;
        part_eroded_internal[part] += internal;
        local.hourglass -= hourglass;
      }

      /** Work done on the bodies: loads, prescribed motion, moving rigid partners. */
      void
      book_external_work(const double work)
      {
        local.external_work += work;
      }

      /** Energy taken out by mass-proportional damping. */
      void
      book_damping(const double dissipated)
      {
        local.damping += dissipated;
      }

      /** Energy stored and dissipated in contact interface @p k. */
      void
      book_interface_work(const unsigned int k, const double work)
      {
        interface_work[k] += work;
      }

      /** The step's kinetic energy product ½ Σ m v^{n+½}·v^{n+3/2} (this rank's share). */
      void
      set_kinetic_product(const double kinetic)
      {
        kinetic_product = kinetic;
      }

      /**
       * Eroded nodes took @p global_loss of kinetic energy with them: booked
       * once (on rank 0), and the kinetic energy product, which erosion
       * changes on every rank, becomes its global value @p global_kinetic
       * less the loss, held on rank 0, as ownership may have moved.
       */
      void
      book_eroded_kinetic(const double global_loss, const double global_kinetic, const bool root)
      {
        local.eroded_kinetic += root ? global_loss : 0.;
        kinetic_product = root ? global_kinetic - global_loss : 0.;
      }

      /** The kinetic energy product summed over the ranks (collective). */
      double
      global_kinetic(const MPI_Comm communicator) const;

      /**
       * The global account (collective): the booked terms summed over the
       * ranks; elastic and plastic energy from the active elements of
       * @p elements (plastic: the dissipation the kernels accumulate from the
       * models' plastic strain increments; elastic: the rest of the stress
       * work).
       */
      EnergyBalance
      global(const ElementArrays &elements, const MPI_Comm communicator) const;

      /** Energy stored and dissipated in each contact interface (collective sums). */
      std::vector<double>
      interface_energies(const MPI_Comm communicator) const;

      /** This rank's share of the internal energy component @p part's eroded elements took away. */
      double
      part_eroded(const unsigned int part) const
      {
        return part_eroded_internal[part];
      }

      /**
       * Every term this rank holds a share of, in the one order a checkpoint
       * writes and reads them: the booked terms of EnergyBalance, the
       * kinetic energy product, each component's and each interface's.
       */
      std::vector<double *>
      terms();

    private:
      EnergyBalance       local;                ///< this rank's sums of the booked terms
      double              kinetic_product = 0;  ///< ½ Σ m v^{n-½}·v^{n+½} over the owned entries
      std::vector<double> part_eroded_internal; ///< per component
      std::vector<double> interface_work;       ///< per contact interface
    };
  } // namespace Solver
} // namespace IceImpact
