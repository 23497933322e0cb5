#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/utilities/plugin_registry.h>

#include <limits>
#include <memory>
#include <string>

namespace IceImpact
{
  /**
   * Temperature inside the iceberg as a function of the depth d below the
   * exposed surface (paper §2.2, Fig. 3; doc/temperature_profiles.md).
   * Profiles are plugins chosen by "Temperature profile/Model"; they share a
   * surface temperature T_s, a core temperature T_c and a profile depth D
   * below which T = T_c. With x = min(d/D, 1) each profile is a function
   * T(x).
   */
  namespace TemperatureProfile
  {
    /** The parameters every profile shares. */
    struct Range
    {
      double surface_temperature = -1.;  ///< T_s [°C]
      double core_temperature    = -16.; ///< T_c [°C]
      double profile_depth       = 1.3;  ///< D [m] (paper §2.2: 1.3 m)
    };

    class Interface
    {
    public:
      virtual ~Interface() = default;

      /** Read the profile's own parameters (its subsection is current). */
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /** Temperature [°C] at depth @p depth [m] (negative depth counts as 0). */
      virtual double
      temperature(const double depth) const = 0;

      /** The warmest temperature of the profile and the entry that sets it. */
      struct Warmest
      {
        double      temperature;
        std::string entry; ///< relative to subsection 'Temperature profile'
      };

      /**
       * The warmest temperature at any depth. Default, for profiles that run
       * monotonically from T_s at the surface to T_c below D: the larger of
       * the two.
       */
      virtual Warmest
      warmest() const
      {
        if (range.surface_temperature >= range.core_temperature)
          return {range.surface_temperature, "Surface temperature"};
        return {range.core_temperature, "Core temperature"};
      }

      void
      set_range(const Range &new_range)
      {
        range = new_range;
      }

      const Range &
      get_range() const
      {
        return range;
      }

    protected:
      /** x = min(d / D, 1), clipped below at 0. */
      double
      normalized_depth(const double depth) const
      {
        const double x = depth / range.profile_depth;
        return x < 0. ? 0. : (x > 1. ? 1. : x);
      }

      Range range;
    };

    using Registry = PluginRegistry<Interface>;

    /** Declare subsection "Temperature profile" with all profiles. */
    void
    declare_parameters(dealii::ParameterHandler &prm);

    /**
     * The profile selected in subsection "Temperature profile". An input
     * error if it is anywhere warmer than @p maximum_temperature [°C] (the
     * material's Material::Interface::maximum_temperature(), e.g. the
     * melting point of ice), naming the entry that makes it so.
     */
    std::unique_ptr<Interface>
    create(dealii::ParameterHandler &prm,
           const double              maximum_temperature = std::numeric_limits<double>::infinity());
  } // namespace TemperatureProfile
} // namespace IceImpact

/** Register a temperature profile; use once in the profile's .cc file. */
#define ICE_IMPACT_REGISTER_TEMPERATURE_PROFILE(Class, name, description) \
  ICE_IMPACT_REGISTER_PLUGIN(::IceImpact::TemperatureProfile::Interface, Class, name, description)
