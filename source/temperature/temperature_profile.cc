#include <deal.II/base/utilities.h>

#include <ice_impact/temperature/temperature_profile.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace TemperatureProfile
  {
    void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Temperature profile");
      prm.declare_entry("Model", "constant", dealii::Patterns::Selection(Registry::selection_pattern()),
                        "Temperature as a function of depth below the exposed "
                        "surface. Choices:" +
                          Registry::documentation());
      prm.declare_entry("Surface temperature", "-1", dealii::Patterns::Double(),
                        "T_s [C] at the exposed surface (the constant profile uses "
                        "it everywhere). Paper ranges: -1 (constant), -1 -> -16, "
                        "-8 -> -16.");
      prm.declare_entry("Core temperature", "-16", dealii::Patterns::Double(),
                        "T_c [C] at and below the profile depth.");
      prm.declare_entry("Profile depth", "1.3", dealii::Patterns::Double(),
                        "D [m]: depth over which the profile runs from T_s to T_c; "
                        "below it T = T_c. Paper §2.2: 1.3 m, just beyond the largest "
                        "penetration of its simulations.");
      Registry::declare_plugin_parameters(prm);
    }


    std::unique_ptr<Interface>
    create(dealii::ParameterHandler &prm, const double maximum_temperature)
    {
      const ScopedSubsection scope(prm, "Temperature profile");
      Range range;
      range.surface_temperature = get_number(prm, "Surface temperature");
      range.core_temperature    = get_number(prm, "Core temperature");
      range.profile_depth       = get_number(prm, "Profile depth");
      require(range.profile_depth > 0, "Profile depth", "must be positive");
      std::unique_ptr<Interface> profile = Registry::create(prm.get("Model"), prm);
      profile->set_range(range);
      const Interface::Warmest warmest = profile->warmest();
      require(warmest.temperature <= maximum_temperature, warmest.entry,
              "the temperature " + dealii::Utilities::to_string(warmest.temperature) +
                " °C is above " + dealii::Utilities::to_string(maximum_temperature) +
                " °C, the highest the body's material model admits (ice melts at 0 °C)");
      return profile;
    }
  } // namespace TemperatureProfile
} // namespace IceImpact
