#include <deal.II/base/parameter_handler.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/body_description.h>
#include <ice_impact/collision/parameter_template.h>

#include <sstream>

namespace IceImpact
{
  namespace Collision
  {
    namespace
    {
      /**
       * Each body 1.1 m below the one before: the default hemispheres
       * (R = 1 m, flat face up) then lie 0.1 m apart, and the first, at
       * 2 m/s downwards, meets the second after 0.05 s.
       */
      void
      place_bodies(dealii::ParameterHandler &prm, const std::vector<std::string> &names)
      {
        prm.enter_subsection("Bodies");
        for (std::size_t k = 0; k < names.size(); ++k)
          {
            prm.enter_subsection(names[k]);
            if (k > 0)
              {
                std::ostringstream z;
                z << -1.1 * k;
                prm.enter_subsection("Placement");
                prm.set("Translation", "0, 0, " + z.str());
                prm.leave_subsection();
              }
            if (k == 0 && names.size() > 1)
              {
                prm.enter_subsection("Boundary conditions");
                prm.set("Initial velocity", "0, 0, -2");
                prm.leave_subsection();
              }
            prm.leave_subsection();
          }
        prm.leave_subsection();
      }


      /** Set the contact interfaces between @p names; returns what they are, for the header. */
      std::string
      set_contact(dealii::ParameterHandler &prm, const std::vector<std::string> &names)
      {
        std::string contact;
        prm.enter_subsection("Contact");
        if (names.size() == 2)
          {
            // The pair through 'two surface', the first body's own surfaces
            // (fragments, faces exposed by erosion) through 'single surface'.
            prm.set("Interfaces", "two surface, single surface");
            prm.enter_subsection("two surface");
            prm.set("Bodies", names[0] + ", " + names[1]);
            prm.leave_subsection();
            prm.enter_subsection("single surface");
            prm.set("Bodies", names[0]);
            prm.leave_subsection();
            contact = "'two surface' between " + names[0] + " and " + names[1] +
                      ",\n#   'single surface' for " + names[0] + "'s own surfaces (erosion, fragments)";
          }
        else if (names.size() > 2)
          {
            // 'two surface' joins one pair; 'single surface' every body with
            // every other and with itself.
            prm.set("Interfaces", "single surface");
            contact = "'single surface' over all bodies (every pair and each\n#   body's own "
                      "surfaces); a rigid body cannot take part in it: list the\n#   others in "
                      "'Contact/single surface/Bodies' and add 'two surface' for its pair";
          }
        else
          contact = "the default 'rigid plate' against " + names[0];
        prm.leave_subsection();
        return contact;
      }
    } // namespace


    void
    write_parameter_template(std::ostream &out, const std::vector<std::string> &requested)
    {
      std::string list, option;
      for (const std::string &name : requested)
        {
          list += (list.empty() ? "" : ", ") + name;
          option += (option.empty() ? "" : ",") + name;
        }
      // The names pass the same checks as in a parameter file.
      const std::vector<std::string> names =
        body_names("subsection Bodies\n set Names = " + list + "\nend\n", /*is_file=*/false);

      dealii::ParameterHandler prm;
      declare_parameters(prm, names);
      prm.enter_subsection("Bodies");
      prm.set("Names", list);
      prm.leave_subsection();
      place_bodies(prm, names);
      const std::string contact = set_contact(prm, names);

      out << "# IceImpact parameter file for the bodies " << list << "\n"
          << "# (written by: ice-impact --print-parameters --bodies " << option << ").\n"
          << "#\n"
          << "# Every entry is listed with its default and documentation; entries that\n"
          << "# differ from the default say so ('# default: ...'). As written, the file\n"
          << "# runs: default hemispheres of ice, each 1.1 m below the one before, the\n"
          << "# first moving down at 2 m/s. Fill in, for each body 'Bodies/<name>':\n"
          << "#   - Shape and its subsection 'Shapes/<shape>' (a mesh of your own:\n"
          << "#     'mesh file', doc/running.md \"Meshes from files\"),\n"
          << "#   - Material model and 'Material models/<model>',\n"
          << "#   - Placement, Temperature profile,\n"
          << "#   - Boundary conditions (Initial velocity, Driven nodes, Fixed nodes);\n"
          << "# and 'Time/End time', 'Output/Directory'.\n"
          << "# Contact: " << contact << ".\n"
          << "# Remove what you do not change: every entry has its default.\n"
          << "\n";
      prm.print_parameters(out, dealii::ParameterHandler::PRM);
    }
  } // namespace Collision
} // namespace IceImpact
