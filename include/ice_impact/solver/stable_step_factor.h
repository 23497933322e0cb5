#pragma once

#include <array>

namespace IceImpact
{
  namespace Solver
  {
    /** How an element's local direction ξ, η or ζ is held by face neighbours. */
    enum class Support
    {
      free,      ///< no neighbour across either face
      one_side,  ///< a neighbour across one of the two faces
      both_sides ///< neighbours across both faces
    };

    /**
     * Factor ≤ 1 on the stable time step l / c of a one-point hexahedron
     * (l = V / largest face area, c the dilatational wave speed) for the
     * coupled stretch modes of the directions its neighbours do not hold
     * (doc/formulation.md, "Stable time step of poorly connected
     * elements"): 1 / sqrt(max(1, λ_max(A))) with
     *   A_de = sqrt(s_d s_e) (δ_de + r (1 - δ_de)),  r = λ / (λ + 2G),
     * s_d = 1 for a free direction, ½ for one held on one side, and a
     * direction held on both sides decoupled with A_dd = 1 (the 1-D bound
     * that l / c is). A lone element gets 1 / sqrt(1 + 2r) (0.734 at
     * ν = 0.3, its breathing mode), a bar one element across
     * 1 / sqrt(1 + r) (0.837), every element of a mesh that is at least
     * two elements thick in each direction 1.
     */
    double
    stable_step_factor(const std::array<Support, 3> &support, const double lambda_over_p_wave);
  } // namespace Solver
} // namespace IceImpact
