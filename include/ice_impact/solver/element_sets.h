#pragma once

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/element_technology.h>
#include <ice_impact/solver/energy_account.h>
#include <ice_impact/solver/subcycling.h>

#include <cstdint>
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
      bool                       junction;   ///< shares nodes with another part (ordered so only with subcycling)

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
        adjacent_parts.clear();
      }

      /**
       * Element @p e, the next of the arrays: it joins the last set if that
       * is of the same component and side, else it begins a new set.
       */
      void
      append(const unsigned int e, const unsigned int part, const unsigned int body,
             const ElementTechnology &technology, const Material::Interface &material, const bool boundary,
             const bool junction);

      /** Which parts share nodes with each part (bit q of entry p; set by ElementBuilder with junctions). */
      void
      set_adjacent_parts(const std::vector<std::uint64_t> &adjacent)
      {
        adjacent_parts = adjacent;
      }
      const std::vector<std::uint64_t> &
      get_adjacent_parts() const
      {
        return adjacent_parts;
      }

      /**
       * The internal forces of the deformable sets on the @p boundary side
       * (or the interior) whose part has the rate @p rate of @p subcycling,
       * over the interval @p time_step, added to @p totals set by set; each
       * component's eroded internal energy booked in @p energy.
       */
      void
      add_internal_forces(const bool boundary, const Subcycling &subcycling, const unsigned int rate,
                          const ElementSettings &settings, const double time_step, const NodalView &nodal,
                          ElementArrays &elements, KernelTotals &totals, EnergyAccount &energy) const;

      /** The least stable step of the deformable sets on this rank, without safety factor (∞ if none). */
      double
      stable_time_step(const ElementSettings &settings, const NodalView &nodal, const ElementArrays &elements) const;

      /** The same for each of @p n_parts parts (∞ for a part without deformable sets here). */
      std::vector<double>
      stable_time_steps(const unsigned int n_parts, const ElementSettings &settings, const NodalView &nodal,
                        const ElementArrays &elements) const;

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
      std::vector<ElementSet>    sets;
      std::vector<std::uint64_t> adjacent_parts;
    };
  } // namespace Solver
} // namespace IceImpact
