#include <deal.II/base/utilities.h>

#include <ice_impact/collision/probes.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
#include <set>
#include <sstream>

namespace IceImpact
{
  namespace Collision
  {
    using namespace dealii;

    namespace
    {
      std::string
      trimmed(const std::string &text)
      {
        const auto first = text.find_first_not_of(" \t");
        return first == std::string::npos ? "" : text.substr(first, text.find_last_not_of(" \t") - first + 1);
      }
    } // namespace


    void
    ProbeSettings::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Probes", "", Patterns::Anything(),
                        "Nodes whose motion time_history.csv reports, as LS-DYNA's NODOUT: a "
                        "comma-separated list of 'name: body: nodes', where nodes is 'nearest "
                        "x y z' (the body's node nearest that point of the reference "
                        "configuration) or a node selection as in 'Fixed nodes' ('boundary 4', "
                        "'box x0 y0 z0 x1 y1 z1', 'plane z 0', joined by ';'). Each probe adds "
                        "the columns ux, uy, uz (displacement [m]) and vx, vy, vz (velocity "
                        "[m/s]) ':<name>', the mass-weighted mean over its nodes that still "
                        "belong to elements. E.g. 'tip: iceberg: nearest 0 0 -1, base: plate: "
                        "boundary 4'. Empty: none.");
    }


    void
    ProbeSettings::parse_parameters(ParameterHandler &prm, const std::vector<std::string> &body_names)
    {
      const std::string entry = "Probes";
      probes.assign(body_names.size(), {});
      std::set<std::string> names;
      for (const std::string &item : Utilities::split_string_list(prm.get(entry)))
        {
          const auto first = item.find(':'), second = item.find(':', first + 1);
          require(first != std::string::npos && second != std::string::npos, entry,
                  "each probe is 'name: body: nodes', got '" + item + "'");
          Solver::Probe     probe;
          const std::string body  = trimmed(item.substr(first + 1, second - first - 1));
          const std::string nodes = trimmed(item.substr(second + 1));
          probe.name              = trimmed(item.substr(0, first));
          require(!probe.name.empty() && probe.name.find_first_of(" \t") == std::string::npos, entry,
                  "a probe's name is one word (it names CSV columns), got '" + probe.name + "'");
          require(names.insert(probe.name).second, entry, "names the probe '" + probe.name + "' twice");
          const auto b = std::find(body_names.begin(), body_names.end(), body);
          require(b != body_names.end(), entry,
                  "probe '" + probe.name + "': there is no body '" + body + "' in 'Bodies/Names'");
          std::istringstream words(nodes);
          std::string        word;
          words >> word;
          if (word == "nearest")
            {
              probe.nearest = true;
              for (unsigned int d = 0; d < 3; ++d)
                require(read_number(words, probe.point[d]), entry,
                        "probe '" + probe.name + "': 'nearest' needs three coordinates, got '" + nodes + "'");
              require((words >> word).fail(), entry,
                      "probe '" + probe.name + "': 'nearest x y z' takes three coordinates, got '" + nodes + "'");
            }
          else
            {
              probe.nodes = Solver::NodeSelector(nodes, entry);
              require(!probe.nodes.empty(), entry, "probe '" + probe.name + "' names no nodes");
            }
          probes[b - body_names.begin()].push_back(probe);
        }
    }
  } // namespace Collision
} // namespace IceImpact
