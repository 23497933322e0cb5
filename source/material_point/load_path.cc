#include <ice_impact/material_point/load_path.h>
#include <ice_impact/utilities/input_error.h>

#include <sstream>

namespace IceImpact
{
  namespace MaterialPoint
  {
    std::vector<PathSegment>
    parse_segments(const std::string &text, const std::string &entry)
    {
      std::vector<PathSegment> segments;
      std::stringstream        rows(text);
      std::string              row;
      while (std::getline(rows, row, ';'))
        {
          if (row.find_first_not_of(" \t\r\n") == std::string::npos)
            continue;
          const std::string where = "segment " + std::to_string(segments.size() + 1);
          std::istringstream in(row);
          long               steps = 0;
          std::string        control;
          PathSegment        segment{};
          in >> steps >> control;
          require(!in.fail() && steps > 0, entry,
                  where + ": must start with a positive number of steps");
          require(control.size() == n_components &&
                    control.find_first_not_of("es") == std::string::npos,
                  entry,
                  where + ": control must be six letters 'e' (strain) or 's' (stress), got '" +
                    control + "'");
          segment.n_steps = static_cast<unsigned int>(steps);
          for (unsigned int c = 0; c < n_components; ++c)
            {
              segment.control[c] = control[c] == 'e' ? Control::strain : Control::stress;
              read_number(in, segment.increment[c]);
              require(!in.fail(), entry, where + ": needs six numbers after the control letters");
            }
          std::string extra;
          require(!(in >> extra), entry, where + ": unexpected '" + extra + "'");
          segments.push_back(segment);
        }
      require(!segments.empty(), entry, "no segments given");
      return segments;
    }
  } // namespace MaterialPoint
} // namespace IceImpact
