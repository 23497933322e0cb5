#pragma once

#include <deal.II/base/partitioner.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/cell_id.h>

#include <ice_impact/solver/body.h>
#include <ice_impact/solver/distributed_mesh.h>
#include <ice_impact/solver/energy_account.h>
#include <ice_impact/solver/nodal_state.h>

#include <array>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The loads and kinematic conditions on this rank's nodes
     * (doc/formulation.md, "Boundary conditions", "Pressure and mass
     * damping", "Gravity"): prescribed velocities (fixed, driven, symmetry
     * planes, rigid bodies) with their reactions, surface pressure as a
     * follower load, mass-proportional damping and gravity. Each force's
     * work is trapezoidal over the step, ½ (f^n + f^{n+1})·Δu^{n+½}, as
     * every other work term of the energy account.
     */
    class NodalLoads
    {
    public:
      /** A face that carries its body's pressure: nodes (local, component 0, outward cyclic order). */
      struct PressureFace
      {
        std::array<unsigned int, 4> nodes;
        unsigned int                body;
        dealii::Point<3>            center; ///< reference, where p(x, t) is evaluated
        dealii::Tensor<1, 3>        force;  ///< on each node, last step
      };

      // Building the loads from the mesh and the node sets (NodeSets::build()).
      /** No prescribed entries. */
      void
      clear_prescribed();
      /**
       * The prescribed velocities of body @p b's node @p node (local,
       * component 0) at @p x, on faces @p boundary_ids: fixed, driven (every
       * node of a rigid body) or held by a symmetry plane; throws InputError
       * for a node both fixed and driven.
       */
      void
      add_prescribed(const Body &b, const unsigned int node, const dealii::Point<3> &x,
                     const std::set<dealii::types::boundary_id> &boundary_ids, const double length_scale);
      /**
       * The damping rate α of each owned DoF's body (@p nodes: component 0
       * of the owned nodes), if any body is damped.
       */
      void
      set_mass_damping(const std::vector<Body> &bodies, const std::vector<unsigned int> &nodes,
                       const std::vector<unsigned int> &node_bodies, const unsigned int n_owned_entries);
      /**
       * The faces under pressure: the boundary faces of owned cells with
       * elements whose ids are in their body's pressure boundaries, each
       * once; a face that carried pressure before keeps its last force.
       */
      void
      find_pressure_faces(const DistributedMesh &mesh, const std::vector<Body> &bodies,
                          const std::vector<Part> &parts, const dealii::Utilities::MPI::Partitioner &partitioner);

      /** Owned DoF indices (local) with a prescribed velocity, and its value. */
      const std::vector<std::pair<unsigned int, double>> &
      prescribed() const
      {
        return prescribed_entries;
      }

      // The loads of a step.
      /** Add the pressure forces at @p time to the owned and ghost entries of the force; returns their work. */
      double
      add_pressure_forces(const std::vector<Body> &bodies, NodalState &nodal, const double time,
                          const double time_step);
      /** The pressure faces' forces at @p time, without their work (a resume restores the last step's). */
      void
      set_pressure_forces(const std::vector<Body> &bodies, const NodalState &nodal, const double time);
      /** Add the mass damping forces of step n+1 to the owned entries of the force; book their work in @p energy. */
      void
      add_mass_damping(NodalState &nodal, const double time_step, EnergyAccount &energy);
      /**
       * Add the body force m_i g of each owned node's body (@p nodes,
       * @p node_bodies) to the force; returns its work over the step that
       * led to u^{n+1}, which in the @p first_step starts from f^0 = 0.
       */
      static double
      add_gravity(const std::vector<Body> &bodies, const std::vector<unsigned int> &nodes,
                  const std::vector<unsigned int> &node_bodies, NodalState &nodal, const double time_step,
                  const bool first_step);
      /**
       * Set the prescribed velocities after the free update over
       * @p mean_time_step; returns the reaction work over @p previous_step
       * (0: the initial state) and corrects the kinetic energy product
       * @p kinetic for the override.
       */
      double
      apply_prescribed_velocities(NodalState &nodal, const double mean_time_step, const double previous_step,
                                  double &kinetic) const;
      /** This rank's share of the reaction of the driven nodes on the body [N]. */
      dealii::Tensor<1, 3>
      local_driven_reaction(const NodalState &nodal) const;

    private:
      /** The force on each node of @p face at @p time, in the present configuration (a quarter of -p ∫ n dA). */
      static dealii::Tensor<1, 3>
      pressure_face_force(const std::vector<Body> &bodies, const NodalState &nodal, const PressureFace &face,
                          const double time);

      std::vector<std::pair<unsigned int, double>> prescribed_entries;
      /** Whether each prescribed entry belongs to the driven layer. */
      std::vector<bool> prescribed_is_driven;
      /** α of each owned DoF's body (empty if no body is damped). */
      std::vector<double>       damping_rate;
      std::vector<PressureFace> pressure_faces;
      /** Cell and face of each of pressure_faces, to carry its force through rebuilds. */
      std::vector<std::pair<dealii::CellId, unsigned int>> pressure_face_keys;
    };
  } // namespace Solver
} // namespace IceImpact
