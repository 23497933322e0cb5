#pragma once

// The modulus the one-point hexahedron's hourglass forces grow with
// ('Element/Hourglass modulus'; doc/formulation.md, "Hourglass forces that
// follow plastic flow").

#include <ice_impact/utilities/simd_lanes.h>

#include <ice_impact/utilities/symmetric_lanes.h>

namespace IceImpact
{
  namespace Solver
  {
    namespace HourglassModulus
    {
      /**
       * The scale of a step's hourglass increments with 'Hourglass modulus =
       * tangent': the elastic share |dev(Δε − Δε_p)| / |dev Δε| of the
       * step's deviatoric strain increment, the ratio of the stress increment
       * the point takes to the one an elastic point would take (for an
       * isotropic elastic law, |dev Δσ| = 2G |dev Δε_e|), bounded below by
       * @p floor and above by 1. A step without plastic strain gives exactly 1.
       */
      template <typename Number>
      DEAL_II_ALWAYS_INLINE inline Number
      tangent_scale(const Number (&strain_increment)[6], const Number (&plastic_increment)[6], const double floor)
      {
        Number total[6], elastic[6];
        const Number mean_total   = (strain_increment[0] + strain_increment[1] + strain_increment[2]) / 3.;
        const Number mean_plastic = (plastic_increment[0] + plastic_increment[1] + plastic_increment[2]) / 3.;
        for (unsigned int k = 0; k < 6; ++k)
          {
            total[k]   = strain_increment[k] - (k < 3 ? mean_total : Number(0.));
            elastic[k] = total[k] - (plastic_increment[k] - (k < 3 ? mean_plastic : Number(0.)));
          }
        const Number total_norm   = SymmetricLanes::contract(total, total);
        const Number elastic_norm = SymmetricLanes::contract(elastic, elastic);
        const Number ratio =
          lane_sqrt(elastic_norm / lane_max(lane_max(elastic_norm, total_norm), Number(1e-300)));
        return lane_select(total_norm > 1e-300, lane_max(Number(floor), ratio), Number(1.));
      }
    } // namespace HourglassModulus
  } // namespace Solver
} // namespace IceImpact
