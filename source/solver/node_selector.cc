#include <ice_impact/solver/node_selector.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <sstream>

namespace IceImpact
{
  namespace Solver
  {
    NodeSelector::NodeSelector(const std::string &text, const std::string &entry)
    {
      std::stringstream parts(text);
      std::string       part;
      while (std::getline(parts, part, ';'))
        {
          std::istringstream in(part);
          std::string        kind;
          if (!(in >> kind))
            continue;
          Criterion c;
          if (kind == "all")
            c.kind = Criterion::Kind::all;
          else if (kind == "boundary")
            {
              int id = -1;
              in >> id;
              require(!in.fail() && id >= 0 && id < 255, entry,
                      "'boundary' needs a boundary id (0-254), got '" + part + "'");
              c.kind        = Criterion::Kind::boundary;
              c.boundary_id = id;
            }
          else if (kind == "box")
            {
              c.kind = Criterion::Kind::box;
              for (unsigned int d = 0; d < 3; ++d)
                read_number(in, c.low[d]);
              for (unsigned int d = 0; d < 3; ++d)
                read_number(in, c.high[d]);
              require(!in.fail(), entry, "'box' needs six numbers x0 y0 z0 x1 y1 z1, got '" + part + "'");
              for (unsigned int d = 0; d < 3; ++d)
                require(c.low[d] <= c.high[d], entry, "'box' corners must be ordered: '" + part + "'");
            }
          else if (kind == "plane")
            {
              std::string axis;
              in >> axis;
              read_number(in, c.value);
              require(!in.fail() && (axis == "x" || axis == "y" || axis == "z"), entry,
                      "'plane' needs an axis x, y or z and a value, got '" + part + "'");
              c.kind = Criterion::Kind::plane;
              c.axis = axis[0] - 'x';
            }
          else
            input_error(entry, "unknown node selection '" + kind +
                                 "' (use boundary, box, plane or all)");
          std::string extra;
          require(!(in >> extra), entry, "unexpected '" + extra + "' in '" + part + "'");
          criteria.push_back(c);
        }
    }


    std::set<dealii::types::boundary_id>
    NodeSelector::boundary_ids() const
    {
      std::set<dealii::types::boundary_id> ids;
      for (const auto &c : criteria)
        if (c.kind == Criterion::Kind::boundary)
          ids.insert(c.boundary_id);
      return ids;
    }


    bool
    NodeSelector::selects(const dealii::Point<3> &                    x,
                          const std::set<dealii::types::boundary_id> &ids,
                          const double                                length_scale) const
    {
      const double tolerance = 1e-6 * length_scale;
      for (const auto &c : criteria)
        switch (c.kind)
          {
            case Criterion::Kind::all:
              return true;
            case Criterion::Kind::boundary:
              if (ids.count(c.boundary_id))
                return true;
              break;
            case Criterion::Kind::box:
              {
                bool inside = true;
                for (unsigned int d = 0; d < 3; ++d)
                  inside = inside && x[d] >= c.low[d] - tolerance && x[d] <= c.high[d] + tolerance;
                if (inside)
                  return true;
                break;
              }
            case Criterion::Kind::plane:
              if (std::abs(x[c.axis] - c.value) <= tolerance)
                return true;
              break;
          }
      return false;
    }
  } // namespace Solver
} // namespace IceImpact
