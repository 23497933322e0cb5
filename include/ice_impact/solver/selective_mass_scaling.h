#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <utility>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Selective mass scaling of the through-thickness modes of solid-shell
     * elements (Olovsson, Simonsson & Unosson 2005; doc/formulation.md,
     * "Selective mass scaling"): M_s = M + Σ_e β_e Σ_pairs (e_i - e_j)(e_i - e_j)ᵀ
     * per component, with (i, j) the bottom and top node of each of the
     * element's four thickness fibres. The added matrix annihilates rigid
     * translation, so the translational mass stays M; only relative motion
     * of a fibre's ends (the thickness modes) is slowed down.
     *
     * The pairs form small connected groups (two nodes across a plate, four
     * at a T-joint where a web's fibres meet the plating's), so M_s a = f
     * is solved exactly group by group, with prescribed components as
     * constraints. The solver's velocity update v += Δt f/m with the lumped
     * mass then stays as it is: effective_force() replaces f by
     * f - (M_s - M) a, for which f/m = a on free DoFs, and on prescribed
     * ones the lumped-mass reaction formula gives the constraint force of
     * M_s.
     */
    class SelectiveMassScaling
    {
    public:
      using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

      /** One thickness fibre: local node indices (component 0) and its β. */
      struct Pair
      {
        unsigned int i, j;
        double       beta;
      };

      /**
       * Set up from @p pairs of every locally relevant (owned or ghost)
       * solid-shell cell (a fibre shared by several cells appears once per
       * cell) and the prescribed owned DoFs (local index, velocity).
       * Collective.
       */
      void
      reinit(const std::vector<Pair> &                           pairs,
             const std::vector<std::pair<unsigned int, double>> &prescribed,
             const VectorType &                                  mass);

      /**
       * Whether no rank has a thickness fibre. The same on every rank:
       * effective_force() exchanges ghost entries, so all ranks call it or
       * none, also when one rank holds no solid shell (the ice) and the
       * other all of them (the hull).
       */
      bool
      empty() const
      {
        return !active_anywhere;
      }

      /**
       * Replace the owned entries of @p force (assembled) by
       * f - (M_s - M) a, a solving M_s a = f with a = (v_prescribed - v)/Δt
       * on prescribed components. Updates the ghost entries of @p force.
       */
      void
      effective_force(VectorType &force, const VectorType &velocity, const double time_step_mean);

      /**
       * ½ Σ_pairs β (v_i - v_j)·(w_i - w_j), v the velocity that the last
       * effective_force() saw and @p w the updated (ghosted) one: the added
       * term of the kinetic energy product ½ vᵀ M_s w. Each pair is counted
       * once over the ranks (by the owner of its first node); local part.
       */
      double
      kinetic_product(const VectorType &w) const;

      /** ½ Σ_pairs β |v_i - v_j|² of the ghosted velocity @p v (local part). */
      double
      kinetic_energy(const VectorType &v) const;

    private:
      struct Group
      {
        std::vector<unsigned int> nodes; ///< local indices, component 0
        std::vector<Pair>         pairs; ///< i, j index into nodes
      };
      std::vector<Group> groups;
      /** Some rank has groups (set collectively by reinit()). */
      bool active_anywhere = false;
      /** The fibres each counted once over the ranks (for the kinetic energy). */
      std::vector<Pair> counted_pairs;
      std::vector<double> old_differences;
      /** The lumped mass, with ghost values. */
      VectorType lumped;
      /** 1 on prescribed DoFs and their velocity (ghosted). */
      VectorType prescribed_flag, prescribed_value;
      /** Solve scratch. */
      std::vector<double> matrix, rhs;
    };
  } // namespace Solver
} // namespace IceImpact
