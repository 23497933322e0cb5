#include <ice_impact/solver/element_technology.h>

namespace IceImpact
{
  namespace Solver
  {
    void
    ElementTechnology::parse_parameters(dealii::ParameterHandler &)
    {}


    void
    ElementTechnology::check_material(const Material::Interface &, const std::string &) const
    {}


    unsigned int
    ElementTechnology::points_per_element() const
    {
      return 0;
    }


    std::array<unsigned int, 8>
    ElementTechnology::vertex_order(const double (&)[8][3]) const
    {
      return {{0, 1, 2, 3, 4, 5, 6, 7}};
    }


    std::array<double, 3>
    ElementTechnology::pair_mass(const double (&)[8][3], const double) const
    {
      return {{0, 0, 0}};
    }


    bool
    ElementTechnology::has_thickness_modes() const
    {
      return false;
    }


    bool
    ElementTechnology::regularises_failure() const
    {
      return true;
    }


    double
    ElementTechnology::partition_weight() const
    {
      return 1.;
    }


    std::shared_ptr<const ElementTechnology>
    default_element_technology(const std::string &name)
    {
      return ElementTechnologyRegistry::instantiate(name);
    }
  } // namespace Solver
} // namespace IceImpact
