#include <ice_impact/material/material_model.h>

namespace IceImpact
{
  namespace Material
  {
    void
    Interface::initialize_point(const PointState &, double *) const
    {}


    double
    Interface::yield_function(const PointState &, const double *) const
    {
      return 0.;
    }


    void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Material models");
      Registry::declare_plugin_parameters(prm);
    }


    std::unique_ptr<Interface>
    create(const std::string &name, dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Material models");
      return Registry::create(name, prm);
    }
  } // namespace Material
} // namespace IceImpact
