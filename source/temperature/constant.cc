#include <ice_impact/temperature/temperature_profile.h>

namespace IceImpact
{
  namespace TemperatureProfile
  {
    /** T(d) = T_s everywhere (paper: constant -1 °C). */
    class Constant : public Interface
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &)
      {}
      void
      parse_parameters(dealii::ParameterHandler &) override
      {}
      double
      temperature(const double) const override
      {
        return range.surface_temperature;
      }
      Warmest
      warmest() const override
      {
        return {range.surface_temperature, "Surface temperature"};
      }
    };
  } // namespace TemperatureProfile
} // namespace IceImpact

ICE_IMPACT_REGISTER_TEMPERATURE_PROFILE(IceImpact::TemperatureProfile::Constant,
                                        "constant",
                                        "T = surface temperature everywhere")
