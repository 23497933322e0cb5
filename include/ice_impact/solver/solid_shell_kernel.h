#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/solid_shell_settings.h>

#include <array>

namespace IceImpact
{
  namespace Solver
  {
    namespace SolidShell
    {
      /**
       * The local vertex order of a solid-shell element: the cyclic
       * relabelling of the reference axes of the hexahedron @p X (vertices
       * in deal.II order) that makes its third axis ζ the thinnest of its
       * three mid-line directions. A cyclic relabelling keeps the
       * orientation (and every deal.II face list), so the permuted vertices
       * are again a hexahedron in deal.II order, with (ξ, η) in-plane.
       * Returns the old vertex index of each new one.
       */
      std::array<unsigned int, 8>
      thickness_order(const double (&X)[8][3]);

      /** Gauss points ζ_k and weights on [-1, 1] (n = 1, ..., max_thickness_points). */
      void
      gauss_rule(const unsigned int n, double *points, double *weights);

      /**
       * The element's length across each local direction ξ, η, ζ (V over
       * the mid-section normal to it) and, for mass scaling, the in-plane
       * length l_s that sets its stable step: the shortest of the lengths
       * at least half the longest, but not below @p minimum_in_plane
       * (SolidShellSettings::mass_scaling_length). A plate cell has one short direction
       * (ζ); the cell where a web meets the plating (web thickness by
       * plating thickness by in-plane size) has two.
       */
      struct Lengths
      {
        std::array<double, 3> across;
        double                in_plane;
        double                volume;
      };
      Lengths
      lengths(const double (&X)[8][3], const double minimum_in_plane = 0);

      /**
       * Mass β added to the relative motion of each node pair across local
       * direction d (d = ξ, η, ζ) of the element @p X (local order, see
       * thickness_order()) of density @p density, so that the modes across
       * the short directions have the stable step @p ratio times the
       * in-plane one (doc/formulation.md, "Selective mass scaling"); 0 for
       * the in-plane directions.
       */
      std::array<double, 3>
      pair_mass(const double (&X)[8][3], const double density, const double ratio,
                const double minimum_in_plane = 0);
    } // namespace SolidShell

    /**
     * Solid-shell elements [begin, end) of one material, nodes in local
     * order (thickness_order()): the velocity gradient at the in-plane
     * centre and each thickness point in a corotational frame, a thickness
     * stress uniform through the thickness (enhanced thickness strain),
     * the model's update at each thickness point, physical hourglass
     * control of the six remaining modes, failure from the thickness mean,
     * and the nodal forces subtracted from @p nodes.force. The material
     * must have isotropic elasticity (Material::Interface::isotropic_elasticity()).
     */
    KernelTotals
    compute_solid_shell_forces(const Material::Interface &model,
                               const ElementSettings &    settings,
                               const SolidShellSettings & shell,
                               const double               time_step,
                               const NodalView &          nodes,
                               ElementArrays &            elements,
                               const unsigned int         begin,
                               const unsigned int         end);

    /**
     * Stable time step of solid-shell elements [begin, end): l / c with l
     * the in-plane length V / (largest side face area) when the thickness
     * modes are mass-scaled (@p mass_scaled), else the thickness (as for a
     * hexahedron), without safety factor.
     */
    double
    solid_shell_stable_time_step(const Material::Interface &model,
                                 const NodalView &          nodes,
                                 const ElementArrays &      elements,
                                 const unsigned int         begin,
                                 const unsigned int         end,
                                 const bool                 current_configuration,
                                 const bool                 mass_scaled,
                                 const double               minimum_in_plane = 0);
  } // namespace Solver
} // namespace IceImpact
