#include <deal.II/base/utilities.h>

#include <ice_impact/contact/node_to_surface.h>
#include <ice_impact/utilities/input_error.h>

#include <sstream>

namespace IceImpact
{
  namespace Contact
  {
    /**
     * Eroding two-surface contact, registered as "two surface": the nodes
     * of one body against the faces of the other and the other way round
     * (symmetric, two-pass), e.g. ice against a deformable hull (LS-DYNA
     * *CONTACT_ERODING_SURFACE_TO_SURFACE). The bodies are named in
     * 'Bodies'.
     */
    class TwoSurface : public NodeToSurfaceInterface
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Bodies", "", dealii::Patterns::Anything(),
                          "The two bodies in contact, by their names in 'Bodies/Names', "
                          "e.g. 'iceberg, hull'.");
        NodeToSurfaceSettings::declare_parameters(prm);
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        names = dealii::Utilities::split_string_list(prm.get("Bodies"));
        require(names.size() == 2, "Bodies", "name exactly two bodies, e.g. 'iceberg, hull'");
        require(names[0] != names[1], "Bodies",
                "names one body twice; use 'single surface' for self-contact");
        NodeToSurfaceSettings parameters;
        parameters.parse_parameters(prm);
        engine = NodeToSurface(parameters);
      }

      std::string
      name() const override
      {
        return "two surface";
      }

      /**
       * The force on the first body of 'Bodies' (the second feels the
       * opposite), summed over its surface nodes, and the nodes in contact
       * (as LS-DYNA's RCFORC per interface).
       */
      ContactReport
      report(const double, const NodalHistory &history, const bool) const override
      {
        const unsigned int        first = body_index(view, names[0], "Contact/two surface/Bodies");
        std::vector<unsigned int> nodes;
        for (unsigned int k = 0; k < view.surface->owned_nodes.size(); ++k)
          if (view.surface->owned_node_bodies[k] == first)
            nodes.push_back(view.surface->owned_nodes[k]);
        ContactReport on_first = sum_nodal_forces(view.communicator, nodes, history.force);
        on_first.n_contact_nodes =
          sum_nodal_forces(view.communicator, view.surface->owned_nodes, history.force).n_contact_nodes;
        on_first.spring_compression = engine.spring_compression(history.state);
        return on_first;
      }

    private:
      NodeToSurface::PairingRule
      pairing_rule(const SolverView &view) const override
      {
        const unsigned int a = body_index(view, names[0], "Contact/two surface/Bodies");
        const unsigned int b = body_index(view, names[1], "Contact/two surface/Bodies");
        return [a, b](const unsigned int node_body, const unsigned int face_body) {
          return (node_body == a && face_body == b) || (node_body == b && face_body == a);
        };
      }

      void
      report_overlap(const double depth) const override
      {
        std::ostringstream text;
        text << depth;
        throw InputError("Contact/two surface/Bodies", "'" + names[0] + "' and '" + names[1] +
                                                         "' overlap by " + text.str() +
                                                         " m at t = 0; place them apart");
      }

      std::vector<std::string> names;
    };
  } // namespace Contact
} // namespace IceImpact

ICE_IMPACT_REGISTER_CONTACT_INTERFACE(IceImpact::Contact::TwoSurface, "two surface",
                                      "eroding contact between the exterior surfaces of two "
                                      "bodies (symmetric node-to-surface penalty with "
                                      "friction).")
