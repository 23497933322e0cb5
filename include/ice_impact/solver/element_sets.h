#pragma once

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/element_technology.h>
#include <ice_impact/solver/energy_account.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Elements [begin, end) of the element arrays that one kernel call
     * computes: one component (so one material and one element technology),
     * all on the partition boundary (some node is a ghost) or all interior.
     */
    struct ElementSet
    {
      unsigned int               begin, end;
      unsigned int               part;       ///< the component, index into ExplicitSolver::get_parts()
      unsigned int               body;       ///< the component's body
      const ElementTechnology *  technology; ///< its body's 'Element technology'
      const Material::Interface *material;   ///< its body's material
      bool                       boundary;   ///< adds forces to ghost entries

      /** Rigid bodies carry no stress: their nodes' motion is prescribed. */
      bool
      deformable() const
      {
        return !material->is_rigid();
      }
    };

    /**
     * The element sets of a rank, in the order of the element arrays: each
     * component's boundary elements first, then the interior ones, so that
     * the ghost entries' forces travel to their owners while the interior
     * elements are computed (doc/formulation.md, "Mesh and partition").
     * Each set runs its technology's kernel and stable step.
     */
    class ElementSets
    {
    public:
      void
      clear()
      {
        sets.clear();
      }

      /**
       * Element @p e, the next of the arrays: it joins the last set if that
       * is of the same component and side, else it begins a new set.
       */
      void
      append(const unsigned int e, const unsigned int part, const unsigned int body,
             const ElementTechnology &technology, const Material::Interface &material, const bool boundary);

      /**
       * The internal forces of the deformable sets on the @p boundary side
       * (or the interior), added to @p totals set by set; each component's
       * eroded internal energy booked in @p energy.
       */
      void
      add_internal_forces(const bool boundary, const ElementSettings &settings, const double time_step,
                          const NodalView &nodal, ElementArrays &elements, KernelTotals &totals,
                          EnergyAccount &energy) const;

      /** The least stable step of the deformable sets on this rank, without safety factor (∞ if none). */
      double
      stable_time_step(const ElementSettings &settings, const NodalView &nodal, const ElementArrays &elements) const;

      /** Elements of deformable bodies on this rank. */
      unsigned int
      n_deformable() const;

      std::vector<ElementSet>::const_iterator
      begin() const
      {
        return sets.begin();
      }
      std::vector<ElementSet>::const_iterator
      end() const
      {
        return sets.end();
      }

    private:
      std::vector<ElementSet> sets;
    };
  } // namespace Solver
} // namespace IceImpact
