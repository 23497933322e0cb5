#include <deal.II/base/mpi.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/utilities/input_error.h>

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
    }


    void
    ContactSettings::parse_parameters(dealii::ParameterHandler &prm)
    {
      penalty_scale        = get_number(prm, "Penalty scale");
      friction_coefficient = get_number(prm, "Friction coefficient");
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
    }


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

      std::vector<std::unique_ptr<Interface>> interfaces;
      for (const auto &n : names)
        {
          interfaces.push_back(Registry::create(n, prm));
          interfaces.back()->settings = settings;
        }
      return interfaces;
    }
  } // namespace Contact
} // namespace IceImpact
