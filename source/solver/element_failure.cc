// The bookkeeping of an element that fails, shared by every element
// technology's kernel (element_kernel.h).

#include <ice_impact/solver/element_kernel.h>

namespace IceImpact
{
  namespace Solver
  {
    void
    fail_element(ElementArrays &elements, const unsigned int e, const Material::FailureMode failure,
                 KernelTotals &totals)
    {
      totals.failed_in_tension += failure == Material::FailureMode::tension;
      Material::PointState &state = elements.states[e];
      state.failed                = true;
      state.stress                = dealii::SymmetricTensor<2, 3>();
      totals.eroded_internal += elements.internal_energy[e] + elements.hourglass_energy[e];
      totals.hourglass_work -= elements.hourglass_energy[e];
      elements.internal_energy[e]  = 0;
      elements.hourglass_energy[e] = 0;
      elements.plastic_energy[e]   = 0;
      ++totals.newly_failed;
    }
  } // namespace Solver
} // namespace IceImpact
