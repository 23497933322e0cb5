// Two interfaces on the same pairs (doc/running.md, "Contact, cuts and
// initial velocities"): 'single surface' pairs every two bodies it lists,
// so with a 'two surface' interface between two of them both push on the
// same node-face pairs and their penalty forces add. Creating the
// interfaces warns, naming both interfaces and the pair, when the
// single-surface list holds both bodies ('all' or by name), and says
// nothing when it holds one of them, as the FPSO files do. Reference:
// the pairing rules of the two interfaces (single surface: both bodies
// listed; two surface: the named pair).

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/utilities/warnings.h>

#include "tests.h"

using namespace IceImpact;
using testing::check;

namespace
{
  /** The warnings of creating the interfaces with single surface/Bodies = @p self. */
  std::string
  warnings(const std::string &self)
  {
    dealii::ParameterHandler prm;
    Contact::declare_parameters(prm);
    prm.parse_input_from_string("subsection Contact\n"
                                "  set Interfaces = single surface, two surface\n"
                                "  subsection single surface\n    set Bodies = " +
                                self +
                                "\n  end\n"
                                "  subsection two surface\n    set Bodies = iceberg, hull\n  end\n"
                                "end\n");
    std::string text;
    const auto  previous = set_warning_sink([&](const std::string &w) { text += w + "\n"; });
    Contact::create_interfaces(prm);
    set_warning_sink(previous);
    return text;
  }

  bool
  names_the_pair(const std::string &text)
  {
    return text.find("'single surface'") != std::string::npos && text.find("'two surface'") != std::string::npos &&
           text.find("between 'iceberg' and 'hull'") != std::string::npos;
  }
} // namespace

int
main()
{
  check(names_the_pair(warnings("all")), "single surface on all bodies with two surface on iceberg, hull: warned");
  check(names_the_pair(warnings("hull, iceberg")), "single surface on hull, iceberg by name: warned");
  check(warnings("iceberg").empty(), "single surface on the iceberg alone (the FPSO files' set-up): no warning");
  testing::log() << warnings("all");
  return testing::finish();
}
