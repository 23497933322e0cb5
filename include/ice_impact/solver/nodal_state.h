#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/element_kernel.h>

#include <mpi.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * The nodal vectors of the central-difference scheme (doc/formulation.md,
     * "Time integration") on one DoF layout, their ghost exchange and the
     * scheme's two updates. Owned entries are this rank's nodes; ghost
     * entries those of the other ranks' nodes of its cells.
     *
     * Between steps u = u^n and v = v^{n+½} hold on owned and ghost entries
     * alike, f = f^n and the mass on owned entries.
     */
    struct NodalState
    {
      VectorType reference_position; ///< X, owned and ghost entries
      VectorType displacement;       ///< u^n
      VectorType velocity;           ///< v^{n+½}
      VectorType force;              ///< f^n (external less internal)
      VectorType mass;               ///< the lumped mass of each DoF
      VectorType reaction;           ///< of the prescribed DoFs, last step
      VectorType damping_force;      ///< −α m v of the last step, for its trapezoidal work

      /**
       * Lay every vector, and @p more (the contact interfaces' nodal
       * state), out on the @p owned and @p relevant entries; all zero.
       */
      void
      reinit(const dealii::IndexSet &owned, const dealii::IndexSet &relevant, const MPI_Comm communicator,
             const std::vector<VectorType *> &more);

      /** The lumped mass: each element's ρ V / 8 on each of its nodes, summed over the ranks (owned entries). */
      void
      lump_mass(const ElementArrays &elements);

      /** u^{n+1} = u^n + Δt v^{n+½} on owned and ghost entries (the ghost velocities are current: no exchange). */
      void
      update_displacements(const double time_step);

      /** f = 0 on owned and ghost entries, before the step's forces are added. */
      void
      zero_forces();

      /** Send the ghost entries' forces to their owners, to be added (finish_force_exchange() waits for them). */
      void
      start_force_exchange();
      void
      finish_force_exchange();

      /**
       * v^{n+3/2} = v^{n+½} + Δt_mean f^{n+1} / m on the owned entries; a
       * node without mass (its cells departed, awaiting compaction) stays
       * at rest. Returns this rank's kinetic energy product
       * ½ Σ m v^{n+½}·v^{n+3/2}; @p not_finite becomes an entry whose
       * velocity is NaN or infinite, if any.
       */
      double
      update_velocities(const double mean_time_step, int &not_finite);

      /** Send the owners' velocities to the ghost entries. */
      void
      exchange_velocities();

      /** ½ Σ m v² over the owned entries (lumped mass only). */
      double
      lumped_kinetic_energy() const;

      /** What the element kernels read and write. */
      NodalView
      view();

      /**
       * The vectors a cell carries through erosion, migration and a
       * checkpoint (the mass and X follow from the elements and the mesh).
       */
      std::vector<VectorType *>
      carried_by_cells();
    };
  } // namespace Solver
} // namespace IceImpact
