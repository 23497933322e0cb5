#pragma once

#include <set>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * What a VTU snapshot holds (doc/running.md, "VTU fields and series"):
     * the fields by name or group, and the bodies whose cells are written.
     * Empty sets mean everything.
     */
    struct VtuSelection
    {
      /** Names of fields ('von_mises', a model's history field) or groups ('stress', 'history'). */
      std::set<std::string> fields;
      /** Indices of the bodies written. */
      std::set<unsigned int> bodies;

      /**
       * The fields and groups a snapshot can hold besides the material
       * models' history fields (the group 'stress' is the six components).
       */
      static const std::vector<std::string> &
      field_names()
      {
        static const std::vector<std::string> names = {"displacement", "velocity", "stress",
                                                        "von_mises",    "pressure", "J2",
                                                        "eps_eq",       "temperature", "depth",
                                                        "part",         "mpi_rank", "damage",
                                                        "nonlocal_pressure", "internal_energy",
                                                        "hourglass_energy", "history"};
        return names;
      }

      /** Whether field @p name, of group @p group ('' for none), is written. */
      bool
      shows(const std::string &name, const std::string &group = "") const
      {
        return fields.empty() || fields.count(name) > 0 || (!group.empty() && fields.count(group) > 0);
      }

      bool
      shows_body(const unsigned int body) const
      {
        return bodies.empty() || bodies.count(body) > 0;
      }
    };
  } // namespace Solver
} // namespace IceImpact
