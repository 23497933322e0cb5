#pragma once

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The global energy account of an explicit run (as LS-DYNA's GLSTAT):
     * every term in J, summed over all ranks. Balance:
     *   kinetic + elastic + plastic + contact + hourglass + bulk viscosity
     *   + damping + eroded kinetic + eroded internal = initial kinetic + external work.
     */
    struct EnergyBalance
    {
      double kinetic         = 0;
      double elastic         = 0; ///< strain energy of the active elements
      double plastic         = 0; ///< dissipated by plastic flow in active elements
      double contact         = 0; ///< stored in and dissipated by contact (penalty + friction)
      double hourglass       = 0;
      double bulk_viscosity  = 0;
      double damping         = 0; ///< dissipated by mass-proportional damping
      double external_work   = 0; ///< by driven/fixed nodes and moving rigid bodies
      double eroded_kinetic  = 0; ///< of nodes removed with eroded elements
      double eroded_internal = 0; ///< internal + hourglass energy of eroded elements
      double initial_kinetic = 0;

      double
      total() const
      {
        return kinetic + elastic + plastic + contact + hourglass + bulk_viscosity + damping +
               eroded_kinetic + eroded_internal;
      }

      /** (total - initial kinetic - external work) / the largest term. */
      double
      relative_error() const
      {
        const double scale = std::max({std::abs(initial_kinetic + external_work), kinetic,
                                       elastic + plastic, std::abs(external_work), 1e-300});
        return (total() - initial_kinetic - external_work) / scale;
      }
    };
  } // namespace Solver
} // namespace IceImpact
