#pragma once

#include <deal.II/base/parameter_handler.h>

namespace IceImpact
{
  namespace Solver
  {
    /** The largest number of thickness points a solid-shell element may have. */
    constexpr unsigned int max_thickness_points = 9;

    /**
     * Settings of the solid-shell element (subsection "Element/Solid
     * shell"; doc/formulation.md, "Solid-shell element").
     */
    struct SolidShellSettings
    {
      /** Gauss points through the thickness at the in-plane centre. */
      unsigned int thickness_points = 5;
      /**
       * Scale of the physical hourglass stiffnesses (1: the energy that the
       * modes' strains have in a rectangular element, with the locking
       * shear terms left out).
       */
      double hourglass_scale = 1.;
      /** Selective mass scaling of the through-thickness modes. */
      bool mass_scaling = true;
      /**
       * The thickness modes' stable step as a multiple of the element's
       * in-plane one: the pair mass is chosen to make it so.
       */
      double mass_scaling_ratio = 1.;
      /**
       * Smallest in-plane length [m] that mass scaling aims at: cells
       * whose own in-plane length is shorter (where three plates cross, all
       * three directions are short) get pair mass across every direction
       * shorter than this. 0: each cell's own in-plane length.
       */
      double mass_scaling_length = 0.;
      /** Secant iterations for a uniform thickness stress in plastic elements. */
      unsigned int thickness_iterations = 4;
      /**
       * Work of one element per step relative to a one-point hexahedron:
       * its weight when the cells are divided among the MPI ranks.
       */
      double partition_weight = 4;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

  } // namespace Solver
} // namespace IceImpact
