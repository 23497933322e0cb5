#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/utilities/input_error.h>
#include <ice_impact/utilities/warnings.h>

#include <algorithm>
#include <sstream>

namespace IceImpact
{
  namespace Contact
  {
    void
    ContactSettings::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Penalty scale", "0.1", dealii::Patterns::Double(),
                        "s in the penalty stiffness k = s m / dt^2 of a node of mass m "
                        "(LS-DYNA SOFT=1 style; its default SOFSCL is 0.1), for every "
                        "penalty interface; m is the smaller of the two masses in contact. "
                        "Contact then never limits the time step; 0 < s <= 0.5.");
      prm.declare_entry("Friction coefficient", "0.15", dealii::Patterns::Double(),
                        "Coulomb friction coefficient of every interface, static = "
                        "dynamic (paper §3.1: 0.15).");
      prm.declare_entry("Contact damping", "0", dealii::Patterns::Double(),
                        "xi: viscous damping of the penalty springs of the node-to-surface "
                        "interfaces as a fraction of critical, a normal force "
                        "2 xi sqrt(k m) v_n against the relative normal velocity while in "
                        "contact (never pulling), m the reduced mass of node and face point "
                        "(LS-DYNA's VDC = 100 xi). 0 (as LS-DYNA's default): an elastic "
                        "contact, a dropped body bounces back; 1: critical, no rebound. "
                        "0 <= xi <= 1 (doc/formulation.md, 'Contact damping').");
    }


    void
    ContactSettings::declare_overrides(dealii::ParameterHandler &prm)
    {
      for (const char *entry : {"Penalty scale", "Friction coefficient", "Contact damping"})
        prm.declare_entry(entry, "", dealii::Patterns::List(dealii::Patterns::Double(), 0, 1),
                          std::string("This interface's own '") + entry +
                            "'; empty: 'Contact/" + entry + "'.");
    }


    ContactSettings
    ContactSettings::overridden(dealii::ParameterHandler &prm) const
    {
      ContactSettings result = *this;
      const auto      own    = [&](const char *entry, double &value) {
        if (prm.get(entry).find_first_not_of(" 	") != std::string::npos)
          value = get_number(prm, entry);
      };
      own("Penalty scale", result.penalty_scale);
      own("Friction coefficient", result.friction_coefficient);
      own("Contact damping", result.damping);
      result.check();
      return result;
    }


    void
    ContactSettings::parse_parameters(dealii::ParameterHandler &prm)
    {
      penalty_scale        = get_number(prm, "Penalty scale");
      friction_coefficient = get_number(prm, "Friction coefficient");
      damping              = get_number(prm, "Contact damping");
      check();
    }


    void
    ContactSettings::check() const
    {
      require(damping >= 0 && damping <= 1, "Contact damping", "must lie in [0, 1]");
      require(penalty_scale > 0 && penalty_scale <= 0.5, "Penalty scale",
              "must lie in (0, 0.5]; larger values make the contact spring unstable "
              "at the stable time step");
      require(friction_coefficient >= 0, "Friction coefficient", "must not be negative");
    }


    ContactReport
    Interface::report(const double /*time*/,
                      const NodalHistory &history,
                      const bool /*with_areas*/) const
    {
      return sum_nodal_forces(view.communicator, view.surface->owned_nodes, history.force);
    }


    ContactReport
    sum_nodal_forces(const MPI_Comm                   communicator,
                     const std::vector<unsigned int> &nodes,
                     const VectorType &               interface_force)
    {
      ContactReport        report;
      dealii::Tensor<1, 3> local;
      unsigned int         n_contact = 0;
      for (const unsigned int i : nodes)
        {
          bool touching = false;
          for (unsigned int c = 0; c < 3; ++c)
            {
              local[c] += interface_force.local_element(i + c);
              touching = touching || interface_force.local_element(i + c) != 0;
            }
          n_contact += touching;
        }
      for (unsigned int c = 0; c < 3; ++c)
        report.force[c] = dealii::Utilities::MPI::sum(local[c], communicator);
      report.n_contact_nodes = dealii::Utilities::MPI::sum(n_contact, communicator);
      return report;
    }


    void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Contact");
      prm.declare_entry("Interfaces", "rigid plate", dealii::Patterns::Anything(),
                        "Contact interfaces acting in the run, comma-separated, or 'none'; "
                        "each is configured in 'Contact/<name>'. Choices:" +
                          Registry::documentation());
      ContactSettings::declare_parameters(prm);
      Registry::declare_plugin_parameters(prm);
      for (const std::string &name : Registry::names())
        {
          const ScopedSubsection scope(prm, name);
          ContactSettings::declare_overrides(prm);
        }
    }


    namespace
    {
      /**
       * A 'single surface' interface pairs every two bodies it lists, so
       * when it lists both bodies of a 'two surface' interface the two
       * push on the same node-face pairs and their penalty forces add:
       * twice the stiffness either would give. Allowed, as in LS-DYNA, but
       * rarely meant; @p names are the interfaces of subsection "Contact".
       */
      void
      warn_of_double_contact(dealii::ParameterHandler &prm, const std::vector<std::string> &names)
      {
        const auto listed = [&](const std::string &name) {
          return std::find(names.begin(), names.end(), name) != names.end();
        };
        if (!listed("single surface") || !listed("two surface"))
          return;
        const auto bodies_of = [&](const std::string &interface) {
          const ScopedSubsection scope(prm, interface);
          return dealii::Utilities::split_string_list(prm.get("Bodies"));
        };
        const std::vector<std::string> self = bodies_of("single surface"), pair = bodies_of("two surface");
        const auto in_self = [&](const std::string &body) {
          return self == std::vector<std::string>{"all"} || std::find(self.begin(), self.end(), body) != self.end();
        };
        if (pair.size() != 2 || !in_self(pair[0]) || !in_self(pair[1]))
          return;
        std::string listed_bodies;
        for (const std::string &body : self)
          listed_bodies += (listed_bodies.empty() ? "" : ", ") + body;
        warn("Contact: 'single surface' (Bodies = " + listed_bodies + ") and 'two surface' (Bodies = " +
             pair[0] + ", " + pair[1] + ") both act between '" + pair[0] + "' and '" + pair[1] +
             "': their penalty forces add. To leave that pair to 'two surface', list only the self-contacting bodies "
             "in 'Contact/single surface/Bodies' (doc/running.md, 'Contact, cuts and initial velocities').");
      }
    } // namespace


    std::vector<std::unique_ptr<Interface>>
    create_interfaces(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Contact");
      ContactSettings        settings;
      settings.parse_parameters(prm);

      std::vector<std::string> names;
      std::stringstream        list(prm.get("Interfaces"));
      std::string              name;
      while (std::getline(list, name, ','))
        {
          name.erase(0, name.find_first_not_of(" \t"));
          name.erase(name.find_last_not_of(" \t") + 1);
          if (name.empty() || (name == "none" && names.empty()))
            continue;
          require(Registry::has(name), "Interfaces",
                  "unknown contact interface '" + name +
                    "'; known interfaces: " + Registry::selection_pattern());
          require(std::find(names.begin(), names.end(), name) == names.end(), "Interfaces",
                  "'" + name + "' is listed twice");
          names.push_back(name);
        }
      warn_of_double_contact(prm, names);

      std::vector<std::unique_ptr<Interface>> interfaces;
      for (const auto &n : names)
        {
          interfaces.push_back(Registry::create(n, prm));
          const ScopedSubsection scope(prm, n);
          interfaces.back()->settings = settings.overridden(prm);
        }
      return interfaces;
    }
  } // namespace Contact
} // namespace IceImpact
