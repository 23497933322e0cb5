#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/utilities/plugin_registry.h>

#include <array>
#include <memory>
#include <string>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * An element technology: how the hexahedral cells of a body become
     * elements (doc/formulation.md, doc/extending.md "Element
     * technologies"). A plugin chosen by name per body ('Bodies/<name>/
     * Element technology'); its own entries live in the 'Element' section
     * (PluginRegistry::declare_plugin_parameters_in_place), so every body
     * of that technology shares them. The solver keeps one contiguous
     * range of elements per part and calls the technology of the range for
     * its forces and its stable step; everything else it asks here, when
     * it builds the element arrays.
     *
     * What every technology shares (ElementArrays): 8 nodes per element,
     * its mean material state in `states` (what failure, output and
     * erosion read), its history row, energies and bulk viscosity; a
     * technology with several stress points per element gets them in
     * `points` (points_per_element()), contiguous in element order.
     */
    class ElementTechnology
    {
    public:
      virtual ~ElementTechnology() = default;

      /** Read the technology's own entries; called in subsection "Element". */
      virtual void
      parse_parameters(dealii::ParameterHandler &prm);

      /**
       * Refuse (with an InputError naming @p entry) a material the
       * technology cannot compute; called once per body.
       */
      virtual void
      check_material(const Material::Interface &model, const std::string &entry) const;

      /** Stress points per element besides its mean state (0: one-point). */
      virtual unsigned int
      points_per_element() const;

      /**
       * The element's local vertex order for the reference vertices @p X
       * (deal.II order): the old index of each new vertex. Default: as is.
       */
      virtual std::array<unsigned int, 8>
      vertex_order(const double (&X)[8][3]) const;

      /**
       * Selective mass scaling (selective_mass_scaling.h): the mass added to
       * the relative motion of the node pairs across each local direction
       * of the element @p X (local order) of density @p density. Default:
       * none.
       */
      virtual std::array<double, 3>
      pair_mass(const double (&X)[8][3], const double density) const;

      /**
       * Whether the technology's elements take part in selective mass
       * scaling (reported with their mass, whether it is switched on or not).
       */
      virtual bool
      has_thickness_modes() const;

      /**
       * Whether the failure regularisations of the one-point hexahedron
       * apply: crack speed, crack band, size-regularised strain, non-local
       * averaging and the step factor of poorly connected elements
       * (ExplicitSolver::set_element_scales).
       */
      virtual bool
      regularises_failure() const;

      /** Work of one element per step relative to a one-point hexahedron (MPI balance). */
      virtual double
      partition_weight() const;

      /**
       * Internal forces of elements [begin, end) of @p model, subtracted
       * from @p nodal.force: the stress update, failure and energies of the
       * step of length @p time_step.
       */
      virtual KernelTotals
      internal_forces(const Material::Interface &model,
                      const ElementSettings &    settings,
                      const double               time_step,
                      const NodalView &          nodal,
                      ElementArrays &            elements,
                      const unsigned int         begin,
                      const unsigned int         end) const = 0;

      /** Stable time step of elements [begin, end), without safety factor. */
      virtual double
      stable_time_step(const Material::Interface &model,
                       const NodalView &          nodal,
                       const ElementArrays &      elements,
                       const unsigned int         begin,
                       const unsigned int         end,
                       const bool                 current_configuration) const = 0;
    };

    using ElementTechnologyRegistry = PluginRegistry<ElementTechnology>;

    /**
     * The technology @p name with its default entries (the one a Body
     * gets unless it is given another).
     */
    std::shared_ptr<const ElementTechnology>
    default_element_technology(const std::string &name = "hexahedron");
  } // namespace Solver
} // namespace IceImpact

/**
 * Register @p Class as the element technology @p name. The class has
 * static declare_parameters(ParameterHandler &), which declares its entries
 * in the 'Element' section (in a subsection of its own if it has many).
 */
#define ICE_IMPACT_REGISTER_ELEMENT_TECHNOLOGY(Class, name, description) \
  ICE_IMPACT_REGISTER_PLUGIN(::IceImpact::Solver::ElementTechnology, Class, name, description)
