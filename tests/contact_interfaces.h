#pragma once

// The contact interfaces of a test, from the 'Contact' entries as a
// parameter file sets them (so that their checks run too).

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/contact/contact_interface.h>

#include <memory>
#include <string>
#include <vector>

namespace testing
{
  /** The interfaces that @p text declares; @p prm keeps the entries read. */
  inline std::vector<std::shared_ptr<IceImpact::Contact::Interface>>
  contact_interfaces(const std::string &text, dealii::ParameterHandler &prm)
  {
    IceImpact::Contact::declare_parameters(prm);
    prm.parse_input_from_string(text);
    std::vector<std::shared_ptr<IceImpact::Contact::Interface>> interfaces;
    for (auto &i : IceImpact::Contact::create_interfaces(prm))
      interfaces.push_back(std::move(i));
    return interfaces;
  }

  /** The interfaces that @p text declares. */
  inline std::vector<std::shared_ptr<IceImpact::Contact::Interface>>
  contact_interfaces(const std::string &text)
  {
    dealii::ParameterHandler prm;
    return contact_interfaces(text, prm);
  }
} // namespace testing
