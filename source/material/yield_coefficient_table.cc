#include <ice_impact/material/yield_coefficient_table.h>
#include <ice_impact/utilities/input_error.h>
#include <ice_impact/utilities/warnings.h>

#include <algorithm>
#include <sstream>

namespace IceImpact
{
  namespace Material
  {
    YieldCoefficientTable::YieldCoefficientTable(
      const std::vector<std::vector<double>> &rows_in_paper_units,
      const std::string &                     entry)
    {
      require(rows_in_paper_units.size() >= 2,
              entry,
              "needs at least two rows 'T, a0, a1, a2' (got " +
                std::to_string(rows_in_paper_units.size()) +
                "); for temperature-independent ice give two rows with equal "
                "coefficients");
      for (unsigned int i = 0; i < rows_in_paper_units.size(); ++i)
        {
          const auto &r = rows_in_paper_units[i];
          require(r.size() == 4, entry, "each row needs 4 numbers: T, a0, a1, a2");
          require(r[1] > 0, entry,
                  "a0 must be positive in row " + std::to_string(i + 1) +
                    " (the stress-free state must be elastic)");
          require(r[3] <= 0, entry,
                  "a2 must not be positive in row " + std::to_string(i + 1) +
                    " (a2 > 0 gives an open, non-convex surface)");
          rows.push_back({r[0], tsai_wu_from_paper_units(r[1], r[2], r[3])});
        }
      const bool increasing = rows[1].temperature > rows[0].temperature;
      for (unsigned int i = 1; i < rows.size(); ++i)
        {
          const double step = rows[i].temperature - rows[i - 1].temperature;
          require(increasing ? step > 0 : step < 0,
                  entry,
                  "temperatures must be strictly increasing or strictly "
                  "decreasing; row " +
                    std::to_string(i + 1) + " breaks the order");
        }
      if (!increasing)
        std::reverse(rows.begin(), rows.end());
    }


    YieldCoefficientTable::YieldCoefficientTable(const YieldCoefficientTable &other)
      : rows(other.rows)
      , warned_about_clamping(other.warned_about_clamping.load())
    {}


    TsaiWuCoefficients
    YieldCoefficientTable::coefficients(const double temperature) const
    {
      if (temperature < rows.front().temperature || temperature > rows.back().temperature)
        {
          if (!warned_about_clamping.exchange(true))
            {
              std::ostringstream message;
              message << "ice temperature " << temperature
                      << " °C lies outside the yield coefficient table ["
                      << rows.front().temperature << ", " << rows.back().temperature
                      << "] °C; the nearest row is used (further such points are "
                         "not reported)";
              warn(message.str());
            }
          return temperature < rows.front().temperature ? rows.front().coefficients :
                                                          rows.back().coefficients;
        }
      // First row with a temperature >= T; the table is short, so linear search.
      unsigned int upper = 1;
      while (upper + 1 < rows.size() && rows[upper].temperature < temperature)
        ++upper;
      const Row &   lo = rows[upper - 1];
      const Row &   hi = rows[upper];
      const double  w  = (temperature - lo.temperature) / (hi.temperature - lo.temperature);
      const auto    mix = [w](const double a, const double b) { return a + w * (b - a); };
      return {mix(lo.coefficients.a0, hi.coefficients.a0),
              mix(lo.coefficients.a1, hi.coefficients.a1),
              mix(lo.coefficients.a2, hi.coefficients.a2)};
    }


    const char *
    YieldCoefficientTable::paper_table_1()
    {
      return "-1, 22.794, 2.051, -0.02279; "
             "-6, 31.736, 2.856, -0.03174; "
             "-11, 39.366, 3.542, -0.03937; "
             "-16, 65.921, 5.932, -0.06592";
    }
  } // namespace Material
} // namespace IceImpact
