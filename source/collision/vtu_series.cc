#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <ice_impact/collision/vtu_series.h>
#include <ice_impact/solver/vtu_output.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
#include <fstream>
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
      joined(const std::vector<std::string> &names)
      {
        std::string text;
        for (const std::string &name : names)
          text += (text.empty() ? "" : ", ") + name;
        return text;
      }

      std::string
      trimmed(const std::string &text)
      {
        const auto first = text.find_first_not_of(" \t");
        return first == std::string::npos ? "" : text.substr(first, text.find_last_not_of(" \t") - first + 1);
      }

      /** 'all' or names of fields (checked); errors name @p entry. */
      std::set<std::string>
      parse_fields(const std::string &text, const std::string &entry, const std::vector<std::string> &history_names)
      {
        const auto names = Utilities::split_string_list(text);
        require(!names.empty(), entry, "name the fields, or 'all'");
        if (names.size() == 1 && names[0] == "all")
          return {};
        const auto &fixed = Solver::VtuSelection::field_names();
        for (const std::string &name : names)
          require(std::find(fixed.begin(), fixed.end(), name) != fixed.end() ||
                    std::find(history_names.begin(), history_names.end(), name) != history_names.end(),
                  entry, "unknown field '" + name + "'; the fields are 'all' or " +
                           joined(fixed) +
                           (history_names.empty() ? "" : ", " + joined(history_names)));
        return std::set<std::string>(names.begin(), names.end());
      }

      /** 'all' or names of bodies (checked), as indices. */
      std::set<unsigned int>
      parse_bodies(const std::string &text, const std::string &entry, const std::vector<std::string> &body_names)
      {
        const auto names = Utilities::split_string_list(text);
        require(!names.empty(), entry, "name the bodies, or 'all'");
        if (names.size() == 1 && names[0] == "all")
          return {};
        std::set<unsigned int> bodies;
        for (const std::string &name : names)
          {
            const auto b = std::find(body_names.begin(), body_names.end(), name);
            require(b != body_names.end(), entry, "there is no body '" + name + "' in 'Bodies/Names'");
            bodies.insert(b - body_names.begin());
          }
        return bodies;
      }
    } // namespace


    void
    VtuSeries::write(const Solver::ExplicitSolver &solver, const std::string &directory,
                     const std::string &basename, State &state) const
    {
      const std::string file = Solver::write_vtu(solver, directory, basename, state.counter++, selection);
      state.snapshots.emplace_back(solver.get_time(), file);
      if (Utilities::MPI::this_mpi_process(solver.get_communicator()) == 0)
        write_record(directory, state);
    }


    void
    VtuSeries::write_record(const std::string &directory, const State &state) const
    {
      std::ofstream pvd(directory + "/" + name + ".pvd");
      DataOutBase::write_pvd_record(pvd, state.snapshots);
    }


    void
    VtuSeries::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("VTU fields", "all", Patterns::Anything(),
                        "Fields of the snapshots of solution.pvd, comma-separated, or 'all': " +
                          joined(Solver::VtuSelection::field_names()) +
                          " ('stress': the six components; 'history': every field the "
                          "material models declare), or a model's history field by name. "
                          "Fewer fields, smaller files.");
      prm.declare_entry("VTU bodies", "all", Patterns::Anything(),
                        "Bodies whose cells solution.pvd shows, comma-separated, or 'all'.");
      prm.declare_entry("Additional VTU series", "", Patterns::Anything(),
                        "More series of snapshots, each with its own interval, fields and "
                        "bodies, separated by ';': 'name: interval [s]: fields: bodies', e.g. "
                        "'hull: 0.001: displacement, von_mises: hull' writes hull.pvd and "
                        "hull_NNNNN.pvtu every millisecond (interval 0: first and last state "
                        "only). Fields and bodies as in 'VTU fields' and 'VTU bodies'. Empty: "
                        "none.");
    }


    std::vector<VtuSeries>
    VtuSeries::parse_parameters(ParameterHandler &              prm,
                                const double                    vtu_interval,
                                const std::vector<std::string> &body_names,
                                const std::vector<std::string> &history_names)
    {
      std::vector<VtuSeries> series(1);
      series[0].name               = "solution";
      series[0].interval           = vtu_interval;
      series[0].selection.fields   = parse_fields(prm.get("VTU fields"), "VTU fields", history_names);
      series[0].selection.bodies   = parse_bodies(prm.get("VTU bodies"), "VTU bodies", body_names);
      const std::string  entry     = "Additional VTU series";
      std::istringstream list(prm.get(entry));
      std::string        item;
      std::set<std::string> names = {"solution", "failed_state"};
      while (std::getline(list, item, ';'))
        {
          if (trimmed(item).empty())
            continue;
          std::vector<std::string> part;
          std::istringstream       words(item);
          for (std::string word; std::getline(words, word, ':');)
            part.push_back(trimmed(word));
          require(part.size() == 4, entry, "each series is 'name: interval: fields: bodies', got '" + item + "'");
          VtuSeries s;
          s.name = part[0];
          require(!s.name.empty() && s.name.find_first_of(" \t/") == std::string::npos, entry,
                  "a series' name is one word without '/' (it names files), got '" + s.name + "'");
          require(names.insert(s.name).second, entry,
                  "the name '" + s.name + "' is taken ('solution' and 'failed_state' are the run's own)");
          s.interval = parse_number(part[1], entry);
          require(s.interval >= 0, entry, "series '" + s.name + "': the interval must be >= 0");
          s.selection.fields = parse_fields(part[2], entry, history_names);
          s.selection.bodies = parse_bodies(part[3], entry, body_names);
          series.push_back(s);
        }
      return series;
    }
  } // namespace Collision
} // namespace IceImpact
