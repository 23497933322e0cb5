#pragma once

#include <ice_impact/material/material_model.h>

namespace IceImpact
{
  namespace Material
  {
    /**
     * A rigid material: it has mass but does not deform, so it carries no
     * stress and does not limit the time step; the solver moves its nodes
     * as one body (e.g. the driven layer glued to the back of the iceberg,
     * paper §3.2). "rigid".
     */
    class Rigid : public Interface
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      double
      density() const override
      {
        return rho;
      }
      double
      p_wave_modulus() const override
      {
        return 0.;
      }
      bool
      is_rigid() const override
      {
        return true;
      }
      /** Strain increments of a rigid body are zero: stress stays zero. */
      void
      update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &strain_increments,
                      const dealii::ArrayView<PointState> &                 states,
                      const HistoryView &                                   history) const override;
      double
      strain_energy_density(const SymmetricTensor<2, 3> &) const override
      {
        return 0.;
      }

    private:
      double rho = 7890.;
    };
  } // namespace Material
} // namespace IceImpact
