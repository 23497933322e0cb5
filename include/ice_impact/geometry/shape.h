#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/utilities/plugin_registry.h>

#include <set>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * The geometry and hexahedral mesh of a body (an iceberg shape, a test
     * block, an imported mesh). Shapes are plugins chosen by name; each
     * reads its parameters from its own subsection. The mesh is built in
     * the body's reference configuration on a serial triangulation, with
     * boundary ids that the shape documents; the solver turns it into the
     * coarse mesh of a distributed triangulation.
     */
    class Shape
    {
    public:
      virtual ~Shape() = default;

      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /** Fill @p tria (empty on entry) with the body's mesh. */
      virtual void
      create_mesh(dealii::Triangulation<3> &tria) const = 0;

      /** The size of the mesh a shape will make, known before it is built. */
      struct ElementEstimate
      {
        double      n_elements = 0; ///< 0: not known before the mesh is read
        std::string entry;          ///< the entry that sets it, e.g. "Element size"
      };

      /**
       * The number of elements create_mesh() will make, from the parameters
       * alone, so that a mesh too large for the machine is refused before
       * it is built (which would take hours or exhaust the memory). The
       * entry is relative to the shape's subsection. Default: not known
       * (an imported mesh has the size its file has).
       */
      virtual ElementEstimate
      estimate_elements() const
      {
        return {};
      }

      /**
       * Boundary ids of faces held by a support or driving layer (not
       * exposed to the ambient water, doc/temperature_profiles.md) unless
       * the parameter file says otherwise; e.g. the flat back face of the
       * sphere.
       */
      virtual std::set<dealii::types::boundary_id>
      default_held_boundary_ids() const
      {
        return {};
      }

      /**
       * Names of the components the mesh's material ids 0, 1, ... stand
       * for, unless the parameter file names them ('Components'); e.g. the
       * members of the FPSO side segment. One component by default.
       */
      virtual std::vector<std::string>
      default_component_names() const
      {
        return {"all"};
      }

      /**
       * What the run's log says of the mesh beyond the shape's name, e.g.
       * the components and boundary ids found in an imported file; empty
       * by default.
       */
      virtual std::string
      summary() const
      {
        return "";
      }
    };

    using ShapeRegistry = PluginRegistry<Shape>;
  } // namespace Geometry
} // namespace IceImpact

/** Register a shape; use once in the shape's .cc file. */
#define ICE_IMPACT_REGISTER_SHAPE(Class, name, description) \
  ICE_IMPACT_REGISTER_PLUGIN(::IceImpact::Geometry::Shape, Class, name, description)
