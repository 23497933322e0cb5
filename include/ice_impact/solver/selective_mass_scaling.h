#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <functional>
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
     * at a T-joint where a web's fibres meet the plating's, more where
     * three plates cross), so M_s a = f is solved exactly group by group,
     * with prescribed components as constraints. The solver's velocity
     * update v += Δt f/m with the lumped mass then stays as it is:
     * effective_force() replaces f by f - (M_s - M) a, for which f/m = a on
     * free DoFs, and on prescribed ones the lumped-mass reaction formula
     * gives the constraint force of M_s.
     *
     * On several ranks a group may span cells of two ranks and reach beyond
     * the ghost layer of either, so that no rank sees all its fibres; a
     * rank solving such a group from what it sees would solve another
     * system than its neighbour, and the two would disagree on the shared
     * nodes' accelerations (a paper-resolution hull run on 2 ranks grew
     * unstable at a web-girder crossing on the partition boundary). So each
     * rank groups the fibres of its own cells; a group that touches a node
     * of another rank's cells or a node this rank does not own is sent to
     * every rank, the groups are joined there, and each joined group is
     * solved once, by the owner of its lowest node, from the nodal values
     * of all its nodes (an extra ghost exchange of those nodes only), and
     * its corrections are added to their owners.
     */
    class SelectiveMassScaling
    {
    public:
      using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

      /** One thickness fibre: global DoF indices (component 0) of its ends and its β. */
      struct Pair
      {
        dealii::types::global_dof_index i, j;
        double                          beta;
      };

      /**
       * Set up from the fibres of this rank's own solid-shell cells (@p
       * owned_pairs, a fibre shared by several cells once per cell), those
       * of its ghost cells (@p ghost_pairs; they only tell which nodes other
       * ranks' fibres reach) and the prescribed owned DoFs (local index,
       * velocity). Collective.
       */
      void
      reinit(const std::vector<Pair> &                           owned_pairs,
             const std::vector<Pair> &                           ghost_pairs,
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
      /** Fibre between nodes i and j of a group (indices into its nodes). */
      struct GroupPair
      {
        unsigned int i, j;
        double       beta;
      };
      struct Group
      {
        std::vector<unsigned int> nodes; ///< local indices (component 0) in the vectors it is solved with
        std::vector<GroupPair>    pairs;
      };
      /**
       * Solve M_s a = f for component @p c of group @p g from the lumped
       * mass, prescribed flag and value, velocity and force @p v; returns
       * β (a_i - a_j) per pair, the pair's added-mass force on i (on j with
       * the opposite sign).
       */
      const std::vector<double> &
      solve(const Group &g, const unsigned int c, const VectorType &lumped_mass,
            const VectorType &flag, const VectorType &value, const VectorType &velocity,
            const VectorType &force, const double dt_mean);

      /**
       * The group of @p pairs: its nodes as @p index_of numbers them, and
       * one pair per fibre with the sum of the β of the cells that share it.
       */
      static Group
      make_group(const std::vector<Pair> &                                       pairs,
                 const std::function<unsigned int(dealii::types::global_dof_index)> &index_of);

      /**
       * Of the groups of the own cells' fibres @p owned_pairs, keep in
       * local_groups those whose nodes are all owned and reached by no
       * fibre of @p ghost_pairs; return the fibres of the others, which may
       * continue on other ranks.
       */
      std::vector<Pair>
      split_off_local_groups(const std::vector<Pair> &owned_pairs, const std::vector<Pair> &ghost_pairs,
                             const dealii::Utilities::MPI::Partitioner &partitioner);

      /**
       * Join the fibres every rank sent (@p outgoing, this rank's) into
       * groups; the owner of a group's lowest node solves it, with the
       * vectors of a partitioner that has the group's nodes as ghosts.
       * Collective.
       */
      void
      join_shared_groups(const std::vector<Pair> &outgoing, const VectorType &mass);

      /** Groups of this rank's own, owned nodes only: solved with the solver's vectors. */
      std::vector<Group> local_groups;
      /**
       * Groups joined across ranks that this rank solves, indexed into the
       * vectors of the extended partitioner (owned plus all their nodes).
       */
      std::vector<Group> joined_groups;
      /** Owned nodes (local index, component 0) of any joined group. */
      std::vector<unsigned int> shared_owned_nodes;
      /** Some rank has groups (set collectively by reinit()). */
      bool active_anywhere = false;
      /** Some rank solves a joined group (collective, like active_anywhere). */
      bool joined_anywhere = false;
      /** The fibres of the owned cells, local indices: each counted once over the ranks. */
      std::vector<GroupPair> counted_pairs;
      std::vector<double> old_differences;
      /** The lumped mass, prescribed flag (1) and velocity of the solver's partition. */
      VectorType lumped, prescribed_flag, prescribed_value;
      /** The same, and force, velocity and correction, with the joined groups' nodes as ghosts. */
      VectorType joined_lumped, joined_flag, joined_value, joined_force, joined_velocity,
        joined_correction;
      /** Solve scratch. */
      std::vector<double> matrix, rhs, pair_force;
    };
  } // namespace Solver
} // namespace IceImpact
