#pragma once

#include <deal.II/base/tensor.h>

#include <string>

namespace IceImpact
{
  namespace Solver
  {
    // What ExplicitSolver reports besides the energy account
    // (energy_balance.h), all summed over the ranks.

    /** Energy held and lost by one component (collective sums). */
    struct PartEnergy
    {
      double internal = 0; ///< stress work on its active elements (elastic + plastic)
      double plastic  = 0; ///< plastic dissipation of its active elements
      double eroded   = 0; ///< internal energy its eroded elements took away
    };

    /** Mass, momentum and kinetic energy of one body (as LS-DYNA's MATSUM). */
    struct BodyMotion
    {
      double               mass = 0;    ///< Σ m_i of its nodes [kg]
      dealii::Tensor<1, 3> momentum;    ///< Σ m_i v_i^{n+½} [N s]
      double               kinetic = 0; ///< ½ Σ m_i |v_i^{n+½}|² [J]
    };

    /** Mass-weighted mean motion of a probe's nodes (Body::probes). */
    struct ProbeMotion
    {
      std::string          name;
      unsigned int         nodes = 0;    ///< that still belong to elements
      dealii::Tensor<1, 3> displacement; ///< u^n [m]
      dealii::Tensor<1, 3> velocity;     ///< v^{n+½} [m/s]
    };

    /** Wall-clock seconds spent in each part of the loop on this rank. */
    struct Timings
    {
      /**
       * internal_force includes material (the constitutive update);
       * communication is the ghost exchange of forces and velocities
       * (including any wait for a slower rank), in neither
       * internal_force nor update.
       */
      double internal_force = 0, material = 0, contact = 0, erosion = 0, update = 0,
             communication = 0;
    };
  } // namespace Solver
} // namespace IceImpact
