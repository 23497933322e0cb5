#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_arrays.h>

#include <array>
#include <map>
#include <memory>
#include <string>

namespace IceImpact
{
  namespace Solver
  {
    class ElementTechnology;

    /** Element technology settings (subsection "Element"). */
    struct ElementSettings
    {
      /** Finite deformation (Hughes-Winget objective update) or small strain. */
      bool finite_deformation = true;
      /** How the hourglass modes of the one-point hexahedron are resisted. */
      enum class HourglassControl
      {
        /** Flanagan & Belytschko (1981): every mode κ (λ + 2G) V Σ_I b_I·b_I / 8. */
        stiffness,
        /**
         * Physical stiffness of the modes' linear strain fields in the
         * element's corotational frame, the parasitic shears of bending left
         * out (Belytschko & Bindeman 1993; doc/formulation.md, "Assumed-strain
         * hourglass control").
         */
        assumed_strain
      };
      HourglassControl hourglass_control = HourglassControl::stiffness;
      /**
       * κ of the stiffness form: the mode stiffness is κ (λ + 2G) V Σ_I
       * b_I·b_I / 8; κ ≈ 0.1 matches the stiffness a fully integrated cube
       * gives the mode.
       */
      double hourglass_coefficient = 0.05;
      /**
       * The modulus the hourglass forces grow with: the elastic one, or the
       * element's tangent along this step's strain increment, the ratio
       * |dev(Δε − Δε_p)| / |dev Δε| of its elastic part, bounded below by
       * hourglass_tangent_floor (doc/formulation.md, "Hourglass forces that
       * follow plastic flow").
       */
      bool tangent_hourglass = false;
      /** Smallest scale of the hourglass increments of a plastic step. */
      double hourglass_tangent_floor = 0.05;
      /**
       * One-point hexahedra computed several at a time, one per SIMD lane
       * (utilities/simd_lanes.h); false: one at a time, the same arithmetic (the
       * reference the vectorised kernel is tested against).
       */
      bool vectorized = true;
      /** LS-DYNA-style bulk viscosity q = ρ l (C_q l ε̇_v² - C_l c ε̇_v), ε̇_v < 0. */
      bool   bulk_viscosity = true;
      double bulk_viscosity_quadratic = 1.5;
      double bulk_viscosity_linear    = 0.06;
      /**
       * Every registered element technology (element_technology.h) with the
       * entries parsed from this section, by name.
       */
      std::map<std::string, std::shared_ptr<const ElementTechnology>> technologies;

      /** The technology @p name as parsed, or with its defaults before any parse. */
      std::shared_ptr<const ElementTechnology>
      technology(const std::string &name) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /** Nodal data the kernel reads and writes (local vector storage). */
    struct NodalView
    {
      const double *reference_position; ///< X
      const double *displacement;       ///< u^{n+1}
      const double *velocity;           ///< v^{n+½} (Δu = Δt v)
      double *      force;              ///< f (internal forces are subtracted)
    };

    /** The values at the 8 nodes of an element (local vector storage). */
    inline void
    gather(const double *values, const std::array<unsigned int, 8> &nodes, double (&out)[8][3])
    {
      for (unsigned int I = 0; I < 8; ++I)
        for (unsigned int c = 0; c < 3; ++c)
          out[I][c] = values[nodes[I] + c];
    }

    /** Node positions of an element: reference, or current (X + u) if @p current. */
    inline void
    gather_positions(const NodalView &nodal, const std::array<unsigned int, 8> &nodes,
                     const bool current, double (&x)[8][3])
    {
      gather(nodal.reference_position, nodes, x);
      if (current)
        for (unsigned int I = 0; I < 8; ++I)
          for (unsigned int c = 0; c < 3; ++c)
            x[I][c] += nodal.displacement[nodes[I] + c];
    }

    /** What one kernel sweep adds up. */
    struct KernelTotals
    {
      double       hourglass_work        = 0; ///< this step
      double       bulk_viscosity_work   = 0; ///< this step
      double       eroded_internal       = 0; ///< energy of elements that failed now
      unsigned int newly_failed          = 0;
      unsigned int failed_in_tension     = 0; ///< of which by the tensile cut-off
      double       material_seconds      = 0; ///< wall time in the material update
      int          inverted_element      = -1; ///< first element with V <= 0, or -1

      /** Add the totals of another sweep (another element range) of the same step. */
      void
      add(const KernelTotals &other)
      {
        hourglass_work += other.hourglass_work;
        bulk_viscosity_work += other.bulk_viscosity_work;
        eroded_internal += other.eroded_internal;
        newly_failed += other.newly_failed;
        failed_in_tension += other.failed_in_tension;
        material_seconds += other.material_seconds;
        if (inverted_element < 0)
          inverted_element = other.inverted_element;
      }
    };

    /**
     * Element @p e fails now: it carries no stress from now on, and its
     * internal and hourglass energy leave the active balance for the eroded
     * term of @p totals. Shared by every element technology's kernel.
     */
    void
    fail_element(ElementArrays &elements, const unsigned int e, const Material::FailureMode failure,
                 KernelTotals &totals);

    /**
     * One-point (uniform strain) hexahedra with Flanagan-Belytschko
     * stiffness hourglass control for elements [begin, end) of one material:
     * strain increment and rotation on the mid-step configuration (Hughes-
     * Winget), batched stress update by @p model (with the elements'
     * history rows, ElementArrays::history), failure check (the
     * element's single point is its mean), hourglass update, and the nodal
     * forces on the end-of-step configuration, subtracted from
     * @p nodes.force. Failed elements carry no stress or hourglass force.
     */
    KernelTotals
    compute_internal_forces(const Material::Interface &model,
                            const ElementSettings &    settings,
                            const double               time_step,
                            const NodalView &          nodes,
                            ElementArrays &            elements,
                            const unsigned int         begin,
                            const unsigned int         end);

    /**
     * Stable time step of elements [begin, end): min over elements of
     * l / c with l = V / (largest face area) and c the dilatational wave
     * speed at the current density (doc/formulation.md), times the
     * element's ElementArrays::step_factor, without safety factor.
     */
    double
    stable_time_step(const Material::Interface &model,
                     const NodalView &          nodes,
                     const ElementArrays &      elements,
                     const unsigned int         begin,
                     const unsigned int         end,
                     const bool                 current_configuration);
  } // namespace Solver
} // namespace IceImpact
