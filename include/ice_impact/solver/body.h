#pragma once

#include <deal.II/grid/tria.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/boundary_conditions.h>
#include <ice_impact/solver/element_technology.h>
#include <ice_impact/solver/node_selector.h>
#include <ice_impact/temperature/temperature_profile.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * One body of a run (doc/running.md, "Bodies"): its placed mesh, its
     * material, how its temperature is set, its boundary conditions and
     * its named components. The solver puts every body's mesh into one
     * triangulation; bodies share no nodes, so they interact only through
     * contact interfaces.
     */
    /**
     * Nodes of a body whose motion the time history reports ('Output/Probes',
     * as LS-DYNA's NODOUT): the nodes a selector chooses, or the node
     * nearest a reference point. Reported as the mass-weighted mean
     * displacement and velocity of the nodes that still belong to elements.
     */
    struct Probe
    {
      std::string  name;
      NodeSelector nodes;          ///< which nodes, unless @p nearest
      bool         nearest = false; ///< the one node nearest @p point
      dealii::Point<3> point;      ///< reference coordinates [m]
    };

    struct Body
    {
      /** Name from 'Bodies/Names', used by contact interfaces and reports. */
      std::string name;
      /**
       * Serial mesh, placed, boundary ids set; each cell's material id is
       * the index of its component in component_names. The solver releases
       * it after its setup (null from then on).
       */
      std::shared_ptr<const dealii::Triangulation<3>> mesh;
      /** Names of the components (parts) for energy reporting, e.g. "outer plating". */
      std::vector<std::string> component_names{"all"};
      std::shared_ptr<const Material::Interface> material;
      /** Temperature from depth (doc/temperature_profiles.md); may be null. */
      std::shared_ptr<const TemperatureProfile::Interface> temperature_profile;
      /** Boundary ids not exposed to the water (held by supports, driven). */
      std::set<dealii::types::boundary_id> held_boundary_ids;
      /**
       * Kinematic conditions on this body's nodes. Every node of a rigid
       * body moves with 'Driven velocity' (or is fixed where 'Fixed nodes'
       * selects it): rigid bodies have prescribed motion.
       */
      BoundaryConditions boundary_conditions;
      /** Its probes ('Output/Probes'). */
      std::vector<Probe> probes;
      /**
       * How its hexahedral cells become elements ('Bodies/<name>/Element
       * technology', element_technology.h): one-point hexahedra unless set.
       */
      std::shared_ptr<const ElementTechnology> technology = default_element_technology();

      bool
      is_rigid() const
      {
        return material->is_rigid();
      }
    };

    /** A component of a body: the unit of energy reporting; cells carry its index. */
    struct Part
    {
      unsigned int body;
      unsigned int component;
      /** "<body>" for a body of one component, else "<body>/<component>". */
      std::string name;
    };
  } // namespace Solver
} // namespace IceImpact
