#include <ice_impact/temperature/temperature_profile.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
#include <vector>

namespace IceImpact
{
  namespace TemperatureProfile
  {
    /**
     * Piecewise-linear T(d) from (depth, temperature) pairs, e.g. field data
     * such as Jones (2007) in paper Fig. 2. Constant beyond the first and
     * last depth. Ignores T_s, T_c and D.
     */
    class Table : public Interface
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Table", "0, -1; 1.3, -16", dealii::Patterns::Anything(),
                          "Rows 'depth [m], temperature [C]' separated by ';', depths "
                          "strictly increasing from >= 0; at least two rows.");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        const auto rows = parse_number_table(prm.get("Table"), "Table", 2);
        require(rows.size() >= 2, "Table", "needs at least two rows 'depth, temperature'");
        for (unsigned int i = 0; i < rows.size(); ++i)
          {
            require(rows[i][0] >= 0, "Table", "depths must not be negative");
            require(i == 0 || rows[i][0] > rows[i - 1][0], "Table",
                    "depths must increase strictly (row " + std::to_string(i + 1) + ")");
            depths.push_back(rows[i][0]);
            temperatures.push_back(rows[i][1]);
          }
      }

      double
      temperature(const double depth) const override
      {
        if (depth <= depths.front())
          return temperatures.front();
        for (unsigned int i = 1; i < depths.size(); ++i)
          if (depth <= depths[i])
            return temperatures[i - 1] + (temperatures[i] - temperatures[i - 1]) *
                                           (depth - depths[i - 1]) / (depths[i] - depths[i - 1]);
        return temperatures.back();
      }

      Warmest
      warmest() const override
      {
        return {*std::max_element(temperatures.begin(), temperatures.end()), "table/Table"};
      }

    private:
      std::vector<double> depths;
      std::vector<double> temperatures;
    };
  } // namespace TemperatureProfile
} // namespace IceImpact

ICE_IMPACT_REGISTER_TEMPERATURE_PROFILE(IceImpact::TemperatureProfile::Table,
                                        "table",
                                        "piecewise-linear (depth, temperature) pairs")
