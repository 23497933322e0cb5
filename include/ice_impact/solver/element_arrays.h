#pragma once

#include <ice_impact/material/point_state.h>

#include <array>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Everything the explicit loop keeps per element (one-point hexahedra,
     * so one material point each), in arrays indexed by the element's
     * position in the rank's element list. Elements are sorted by material
     * so that each material is one contiguous range.
     */
    struct ElementArrays
    {
      /** Local vector index of component 0 of each of the 8 vertices. */
      std::vector<std::array<unsigned int, 8>> nodes;
      /** The material-point history (stress, plastic strain, T, ...). */
      std::vector<Material::PointState> states;
      /** Flanagan-Belytschko hourglass forces Q_α (4 modes x 3 components). */
      std::vector<std::array<double, 12>> hourglass;
      /** Reference volume and density (ρ V is the element's mass). */
      std::vector<double> reference_volume;
      std::vector<double> density;
      /** Work done on the element by its stress and by hourglass forces. */
      std::vector<double> internal_energy;
      std::vector<double> hourglass_energy;
      /** Bulk viscosity pressure q of the last step (for its trapezoidal work). */
      std::vector<double> bulk_viscosity;
      /** Index of the element's cell in the rank's list of owned cells. */
      std::vector<unsigned int> cell_index;

      unsigned int
      size() const
      {
        return nodes.size();
      }

      void
      resize(const unsigned int n)
      {
        nodes.resize(n);
        states.resize(n);
        hourglass.resize(n);
        reference_volume.resize(n);
        density.resize(n);
        internal_energy.resize(n);
        hourglass_energy.resize(n);
        bulk_viscosity.resize(n);
        cell_index.resize(n);
      }
    };
  } // namespace Solver
} // namespace IceImpact
