#pragma once

#include <ice_impact/solver/element_technology.h>
#include <ice_impact/solver/solid_shell_settings.h>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The solid-shell element (solid_shell_kernel.h, doc/formulation.md
     * "Solid-shell element"): plates meshed with one hexahedron through the
     * thickness, the thinnest direction of each cell, with thickness points
     * and selective mass scaling of the thickness modes. Its entries are
     * 'Element/Solid shell'.
     */
    class SolidShellTechnology : public ElementTechnology
    {
    public:
      SolidShellTechnology() = default;
      explicit SolidShellTechnology(const SolidShellSettings &settings);

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      check_material(const Material::Interface &model, const std::string &entry) const override;
      unsigned int
      points_per_element() const override;
      std::array<unsigned int, 8>
      vertex_order(const double (&X)[8][3]) const override;
      std::array<double, 3>
      pair_mass(const double (&X)[8][3], const double density) const override;
      bool
      has_thickness_modes() const override;
      bool
      regularises_failure() const override;
      double
      partition_weight() const override;

      KernelTotals
      internal_forces(const Material::Interface &model,
                      const ElementSettings &    settings,
                      const double               time_step,
                      const NodalView &          nodal,
                      ElementArrays &            elements,
                      const unsigned int         begin,
                      const unsigned int         end) const override;

      double
      stable_time_step(const Material::Interface &model,
                       const NodalView &          nodal,
                       const ElementArrays &      elements,
                       const unsigned int         begin,
                       const unsigned int         end,
                       const bool                 current_configuration) const override;

      SolidShellSettings settings;
    };
  } // namespace Solver
} // namespace IceImpact
