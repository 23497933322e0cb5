#include <ice_impact/temperature/temperature_profile.h>

namespace IceImpact
{
  namespace TemperatureProfile
  {
    /** T = T_s + (T_c - T_s) x, x = min(d/D, 1) (paper Fig. 3, "linear"). */
    class Linear : public Interface
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &)
      {}
      void
      parse_parameters(dealii::ParameterHandler &) override
      {}
      double
      temperature(const double depth) const override
      {
        return range.surface_temperature +
               (range.core_temperature - range.surface_temperature) * normalized_depth(depth);
      }
    };
  } // namespace TemperatureProfile
} // namespace IceImpact

ICE_IMPACT_REGISTER_TEMPERATURE_PROFILE(IceImpact::TemperatureProfile::Linear,
                                        "linear",
                                        "T_s + (T_c - T_s) min(d/D, 1)")
