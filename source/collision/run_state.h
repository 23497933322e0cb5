#pragma once

// The run's own state stored with each checkpoint (run_session.cc).

#include <ice_impact/collision/vtu_series.h>

#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Collision
  {
    /**
     * What the run keeps besides the solver, stored with each checkpoint:
     * the output counters, so that a resumed run writes the same files.
     */
    struct RunState
    {
      /** Per VTU series, 'solution' first. */
      std::vector<VtuSeries::State> series;
      unsigned int                  csv_rows = 0; ///< rows of time_history.csv
      /** Each postprocessor's save(), by its name as a column suffix. */
      std::map<std::string, std::string> postprocessors;
      /** Wall time of the run up to this state, over the segments it resumed from. */
      double wall_seconds = 0;

      explicit RunState(const unsigned int n_series)
        : series(n_series)
      {}

      std::string
      text() const
      {
        std::ostringstream out;
        out << std::setprecision(17) << "vtu_counter " << series[0].counter << "\nnext_vtu "
            << series[0].next << "\ncsv_rows " << csv_rows << "\nwall_seconds " << wall_seconds
            << '\n';
        for (const auto &[name, text] : postprocessors)
          out << "postprocessor " << name << ' ' << text << '\n';
        for (const auto &[t, name] : series[0].snapshots)
          out << "snapshot " << t << ' ' << name << '\n';
        for (unsigned int k = 1; k < series.size(); ++k)
          {
            out << "series " << k << ' ' << series[k].counter << ' ' << series[k].next << '\n';
            for (const auto &[t, name] : series[k].snapshots)
              out << "series_snapshot " << k << ' ' << t << ' ' << name << '\n';
          }
        return out.str();
      }

      static RunState
      parse(const std::string &text, const unsigned int n_series)
      {
        RunState           state(n_series);
        std::istringstream in(text);
        std::string        key;
        const auto         series_of = [&](std::istream &in) -> VtuSeries::State & {
          unsigned int k = 0;
          in >> k;
          if (!in || k >= state.series.size())
            throw std::runtime_error("the checkpoint's run state has a VTU series that the "
                                     "parameters ('Output/Additional VTU series') do not");
          return state.series[k];
        };
        while (in >> key)
          if (key == "vtu_counter")
            in >> state.series[0].counter;
          else if (key == "next_vtu")
            in >> state.series[0].next;
          else if (key == "csv_rows")
            in >> state.csv_rows;
          else if (key == "postprocessor")
            {
              std::string name, text;
              in >> name;
              std::getline(in, text);
              state.postprocessors[name] = text.empty() ? text : text.substr(1);
            }
          else if (key == "wall_seconds")
            in >> state.wall_seconds;
          else if (key == "snapshot" || key == "series_snapshot")
            {
              VtuSeries::State &series = key == "snapshot" ? state.series[0] : series_of(in);
              std::pair<double, std::string> snapshot;
              in >> snapshot.first >> snapshot.second;
              series.snapshots.push_back(snapshot);
            }
          else if (key == "series")
            {
              VtuSeries::State &series = series_of(in);
              in >> series.counter >> series.next;
            }
          else
            throw std::runtime_error("the checkpoint's run state has an unknown entry '" + key + "'");
        return state;
      }
    };
  } // namespace Collision
} // namespace IceImpact
