#include <deal.II/base/symmetric_tensor.h>

#include <ice_impact/solver/stable_step_factor.h>

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    double
    stable_step_factor(const std::array<Support, 3> &support, const double lambda_over_p_wave)
    {
      // The stretch α_d of each local direction has the energy density
      // ½ (λ + 2G) [Σ α_d² + r Σ_{d≠e} α_d α_e] and moves the element's
      // nodes across d: all of them if no neighbour holds d (mass share 1),
      // the free side's only if one does (½). Across a direction held on
      // both sides the stretch alternates from element to element, so its
      // coupling to the others averages out and the 1-D bound l / c holds.
      double s[3];
      for (unsigned int d = 0; d < 3; ++d)
        s[d] = support[d] == Support::free ? 1. : support[d] == Support::one_side ? 0.5 : 1.;
      dealii::SymmetricTensor<2, 3> A;
      for (unsigned int d = 0; d < 3; ++d)
        for (unsigned int e = d; e < 3; ++e)
          {
            const bool decoupled =
              d != e && (support[d] == Support::both_sides || support[e] == Support::both_sides);
            A[d][e] = decoupled ? 0. : std::sqrt(s[d] * s[e]) * (d == e ? 1. : lambda_over_p_wave);
          }
      const double largest = dealii::eigenvalues(A)[0];
      return 1. / std::sqrt(std::max(1., largest));
    }
  } // namespace Solver
} // namespace IceImpact
