#include <ice_impact/material/elastic_constants.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <sstream>

namespace IceImpact
{
  namespace Material
  {
    namespace
    {
      std::string
      to_string(const double x)
      {
        std::ostringstream s;
        s << x;
        return s.str();
      }
    } // namespace

    void
    ElasticConstants::declare_parameters(dealii::ParameterHandler &prm,
                                         const double              density,
                                         const double              youngs_modulus,
                                         const double              poissons_ratio)
    {
      prm.declare_entry("Density", to_string(density), dealii::Patterns::Double(),
                        "Mass density [kg/m^3]; must be positive.");
      prm.declare_entry("Young's modulus", to_string(youngs_modulus),
                        dealii::Patterns::Double(),
                        "Young's modulus E [Pa]; must be positive.");
      prm.declare_entry("Poisson's ratio", to_string(poissons_ratio),
                        dealii::Patterns::Double(),
                        "Poisson's ratio nu; must satisfy -1 < nu < 0.5.");
    }


    void
    ElasticConstants::parse_parameters(dealii::ParameterHandler &prm)
    {
      density        = get_number(prm, "Density");
      youngs_modulus = get_number(prm, "Young's modulus");
      poissons_ratio = get_number(prm, "Poisson's ratio");
      require(density > 0, "Density", "must be positive (got " + to_string(density) + ")");
      require(youngs_modulus > 0, "Young's modulus",
              "must be positive (got " + to_string(youngs_modulus) + ")");
      require(poissons_ratio > -1. && poissons_ratio < 0.5, "Poisson's ratio",
              "must lie in (-1, 0.5) (got " + to_string(poissons_ratio) +
                "); 0.5 would make the bulk modulus infinite");
      compute_moduli();
    }


    void
    ElasticConstants::compute_moduli()
    {
      bulk_modulus   = youngs_modulus / (3. * (1. - 2. * poissons_ratio));
      shear_modulus  = youngs_modulus / (2. * (1. + poissons_ratio));
      lame_lambda    = bulk_modulus - 2. * shear_modulus / 3.;
      p_wave_modulus = lame_lambda + 2. * shear_modulus;
    }


    double
    ElasticConstants::wave_speed() const
    {
      return std::sqrt(p_wave_modulus / density);
    }


    double
    ElasticConstants::rayleigh_wave_speed() const
    {
      const double c_s = std::sqrt(shear_modulus / density);
      const double k2  = shear_modulus / p_wave_modulus; // κ²
      // R(ξ) = (2 - ξ²)² - 4 sqrt(1 - κ²ξ²) sqrt(1 - ξ²) has the trivial
      // root ξ = 0 and the Rayleigh root, with R(0.5) < 0 < R(1) for every
      // ν in (-1, 0.5) (the root runs from 0.69 at ν = -1 to 0.955 at
      // ν = 0.5): bisect there.
      const auto R = [k2](const double x) {
        const double x2 = x * x;
        return (2 - x2) * (2 - x2) - 4 * std::sqrt(1 - k2 * x2) * std::sqrt(1 - x2);
      };
      double low = 0.5, high = 1.;
      for (unsigned int i = 0; i < 60; ++i)
        {
          const double mid = 0.5 * (low + high);
          (R(mid) < 0 ? low : high) = mid;
        }
      return 0.5 * (low + high) * c_s;
    }
  } // namespace Material
} // namespace IceImpact
