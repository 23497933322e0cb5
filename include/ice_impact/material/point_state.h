#pragma once

#include <deal.II/base/symmetric_tensor.h>

namespace IceImpact
{
  namespace Material
  {
    using dealii::SymmetricTensor;

    /**
     * What every material point carries from step to step, whatever its
     * model: the quadrature-point history of deal.II's step-18 that the
     * solver itself reads (stress for the forces, plastic strain for the
     * dissipation, failure for erosion). A model's own history (constants,
     * flags, internal variables) lives in a separate per-point row, see
     * Interface::history_names() and point_history.h.
     * Stress is Cauchy stress, tension positive [Pa] (doc/ice_model.md).
     */
    struct PointState
    {
      SymmetricTensor<2, 3> stress;
      /** Plastic strain tensor, rotated with the stress at finite strain. */
      SymmetricTensor<2, 3> plastic_strain;
      /** Accumulated equivalent plastic strain, sum of sqrt(2/3 dεp:dεp). */
      double equivalent_plastic_strain = 0.;
      /** Temperature [°C], set once before the collision (paper §2.2). */
      double temperature = 0.;
      /** Reference-configuration distance to the exposed surface [m]. */
      double depth = 0.;
      /** Set when the point's element has failed: it carries no stress. */
      bool failed = false;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int /*version*/)
      {
        archive &stress &plastic_strain &equivalent_plastic_strain &temperature &depth &failed;
      }
    };

    /** Why an element fails (paper Eq. 2 for ice; strain limit for steel). */
    enum class FailureMode
    {
      none,
      tension,       ///< p below the cut-off pressure
      plastic_strain ///< equivalent plastic strain above the failure strain
    };

    /** Pressure p = -tr(σ)/3, compression positive. */
    inline double
    pressure(const SymmetricTensor<2, 3> &stress)
    {
      return -dealii::trace(stress) / 3.;
    }

    /** J2 = ½ s:s with s = dev σ. */
    inline double
    second_deviatoric_invariant(const SymmetricTensor<2, 3> &stress)
    {
      const SymmetricTensor<2, 3> s = dealii::deviator(stress);
      return 0.5 * (s * s);
    }
  } // namespace Material
} // namespace IceImpact
