#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <ice_impact/solver/node_selector.h>

#include <array>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Kinematic boundary conditions (doc/formulation.md), subsection "Boundary
     * conditions": fixed nodes (zero velocity), a driven layer with a
     * prescribed constant velocity (the rigid layer glued to the back of
     * the iceberg in paper §3.2), symmetry planes (zero normal velocity),
     * the initial velocity of the body and the gravitational body force.
     */
    struct BoundaryConditions
    {
      NodeSelector         fixed;
      NodeSelector         driven;
      dealii::Tensor<1, 3> driven_velocity;
      /** Which velocity components the driven layer prescribes. */
      std::array<bool, 3> driven_components{{true, true, true}};
      /** Symmetry planes: (axis, coordinate). */
      std::vector<std::pair<unsigned int, double>> symmetry_planes;
      dealii::Tensor<1, 3>                         initial_velocity;
      /**
       * The initial velocity as a function of the reference position (3
       * components), instead of the constant initial_velocity; null: none.
       */
      std::shared_ptr<const dealii::Function<3>> initial_velocity_function;
      /** Nodes that start with initial_velocity (the others at rest). */
      NodeSelector initial_velocity_region{"all", "Initial velocity region"};
      /** Gravitational acceleration [m/s²]: nodal body force m_i g (doc/formulation.md). */
      dealii::Tensor<1, 3> gravity;
      /** Boundary ids of the faces that carry 'Pressure'. */
      std::set<dealii::types::boundary_id> pressure_boundaries;
      /**
       * Pressure p(x, y, z, t) [Pa] on them, following the deformed faces;
       * null: none. Not const: the solver sets its time.
       */
      std::shared_ptr<dealii::Function<3>> pressure;
      /** α [1/s] of the mass-proportional damping force -α m v on every node. */
      double mass_damping = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Solver
} // namespace IceImpact
