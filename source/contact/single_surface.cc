#include <deal.II/base/utilities.h>

#include <ice_impact/contact/node_to_surface.h>
#include <ice_impact/utilities/input_error.h>

#include <sstream>

namespace IceImpact
{
  namespace Contact
  {
    /**
     * Eroding single-surface contact, registered as "single surface": every
     * exterior node of the bodies named in 'Bodies' against every exterior
     * face of those bodies, its own cells' faces excepted -- the ice
     * self-contact that the paper uses in every run (§3.1) so that fragments
     * and surfaces exposed by erosion push on each other (LS-DYNA
     * *CONTACT_ERODING_SINGLE_SURFACE over a part set).
     */
    class SingleSurface : public NodeToSurfaceInterface
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Bodies", "all", dealii::Patterns::Anything(),
                          "Bodies whose surfaces take part, by their names in 'Bodies/Names', "
                          "or 'all'. Each named body must be deformable: a rigid body has no "
                          "self-contact.");
        NodeToSurfaceSettings::declare_parameters(prm);
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        names = dealii::Utilities::split_string_list(prm.get("Bodies"));
        require(!names.empty(), "Bodies", "name the bodies, or 'all'");
        NodeToSurfaceSettings parameters;
        parameters.parse_parameters(prm);
        engine = NodeToSurface(parameters);
      }

      std::string
      name() const override
      {
        return "single surface";
      }

    private:
      NodeToSurface::PairingRule
      pairing_rule(const SolverView &view) const override
      {
        if (names.size() == 1 && names[0] == "all")
          return [](unsigned int, unsigned int) { return true; };
        std::vector<bool> member(view.body_names.size(), false);
        for (const std::string &n : names)
          {
            const unsigned int b = body_index(view, n, "Contact/single surface/Bodies");
            if (view.body_is_rigid[b])
              throw InputError("Contact/single surface/Bodies",
                               "body '" + n + "' is rigid: a rigid body has no self-contact; "
                               "use 'two surface' for contact with it");
            member[b] = true;
          }
        return [member](const unsigned int node_body, const unsigned int face_body) {
          return member[node_body] && member[face_body];
        };
      }

      void
      report_overlap(const double depth) const override
      {
        std::ostringstream text;
        text << depth;
        throw InputError("Contact/Interfaces", "'single surface': the bodies' surfaces penetrate "
                                               "each other by " +
                                                 text.str() + " m at t = 0; check the meshes");
      }

      std::vector<std::string> names;
    };
  } // namespace Contact
} // namespace IceImpact

ICE_IMPACT_REGISTER_CONTACT_INTERFACE(IceImpact::Contact::SingleSurface, "single surface",
                                      "eroding self-contact of the bodies' exterior surfaces "
                                      "(symmetric node-to-surface penalty with friction); a "
                                      "node never contacts the faces of its own cells.")
