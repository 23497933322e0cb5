#pragma once

#include <ice_impact/material/elastic_material.h>
#include <ice_impact/material/hardening_curve.h>

#include <memory>

namespace IceImpact
{
  namespace Material
  {
    /**
     * Von Mises (J2) plasticity with piecewise-linear isotropic hardening
     * and erosion at a failure strain: LS-DYNA's
     * *MAT_PIECEWISE_LINEAR_PLASTICITY, the hull steel of paper Table 2
     * (doc/steel_model.md). Radial return, exact for piecewise-linear
     * hardening. Registered as "j2 steel".
     */
    class J2Steel : public ElasticMaterial
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &strain_increments,
                      const dealii::ArrayView<PointState> &                 states,
                      const HistoryView &                                   history) const override;

      /** sqrt(3 J2) - σ_y(ε_eq). */
      double
      yield_function(const PointState &state, const double *history) const override;

      /** Fails (erodes) when ε_eq reaches the failure strain. */
      FailureMode
      failure_mode(const double pressure, const double strain_measure) const override;

      const HardeningCurve &
      hardening() const
      {
        return *curve;
      }

    private:
      std::unique_ptr<HardeningCurve> curve;
      double                          failure_strain = 0.2;
      bool                            erosion        = true;
    };
  } // namespace Material
} // namespace IceImpact
