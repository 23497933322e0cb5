// A temperature profile as a plugin: the iceberg's temperature after it has
// been exposed to warmer water for a given time, from heat conduction
// (cookbooks/heat_conduction_profile/doc.md). Built as a shared library of
// its own and loaded by the parameter file's 'Additional shared libraries'
// entry; no file of IceImpact changes.
#include <ice_impact/temperature/temperature_profile.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace HeatConduction
{
  using namespace IceImpact;

  /**
   * Ice at the core temperature T_c whose surface is held at T_s from time
   * 0 on (calving into water at T_s): the solution of the heat equation
   * dT/dt = κ d²T/dd² in the half-space d > 0 (Carslaw & Jaeger 1959,
   * "Conduction of heat in solids", §2.5),
   *
   *   T(d, t) = T_c + (T_s - T_c) erfc(d / (2 sqrt(κ t))).
   *
   * The exposure time t replaces the shared profile depth D, which this
   * profile ignores: the warm layer deepens as sqrt(κ t). The half-space
   * holds while the diffusion length is small against the iceberg's size.
   */
  class Profile : public TemperatureProfile::Interface
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Exposure time", "259200", dealii::Patterns::Double(),
                        "Time t [s] since the surface came to T_s. Default 3 days: "
                        "then T lies within 10 % of T_c - T_s of the core "
                        "temperature below 1.3 m, the paper's profile depth.");
      prm.declare_entry("Thermal diffusivity", "1.2e-6", dealii::Patterns::Double(),
                        "κ = k / (ρ c) [m²/s]; 1.2e-6 for ice at -10 °C "
                        "(k = 2.3 W/(m K), ρ = 917 kg/m³, c = 2050 J/(kg K)).");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      const double t     = get_number(prm, "Exposure time");
      const double kappa = get_number(prm, "Thermal diffusivity");
      require(t > 0, "Exposure time", "must be positive");
      require(kappa > 0, "Thermal diffusivity", "must be positive");
      diffusion_length = 2 * std::sqrt(kappa * t);
    }

    double
    temperature(const double depth) const override
    {
      const double d = depth > 0 ? depth : 0.;
      return range.core_temperature + (range.surface_temperature - range.core_temperature) *
                                        std::erfc(d / diffusion_length);
    }

  private:
    double diffusion_length = 1.;
  };
} // namespace HeatConduction

ICE_IMPACT_REGISTER_TEMPERATURE_PROFILE(
  HeatConduction::Profile,
  "heat conduction",
  "T_c + (T_s - T_c) erfc(d / (2 sqrt(kappa t))): ice at T_c whose surface has been "
  "at T_s for the 'Exposure time' t (heat-conduction plugin, cookbook)")
