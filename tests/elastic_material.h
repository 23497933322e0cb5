#pragma once

// A material of the library for test bodies, set up through the model's
// own parameters (so that its checks run too).

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/material/material_model.h>

#include <memory>
#include <string>

#include "tests.h"

namespace testing
{
  /** Linear elastic: Young's modulus @p E [Pa], Poisson's ratio @p nu, density @p rho [kg/m³]. */
  inline std::shared_ptr<const IceImpact::Material::Interface>
  linear_elastic(const double E, const double nu, const double rho)
  {
    dealii::ParameterHandler prm;
    IceImpact::Material::declare_parameters(prm);
    prm.parse_input_from_string("subsection Material models\n  subsection linear elastic\n"
                                "    set Young's modulus = " + fmt(E, 17) +
                                "\n    set Poisson's ratio = " + fmt(nu, 17) +
                                "\n    set Density         = " + fmt(rho, 17) + "\n  end\nend\n");
    return IceImpact::Material::create("linear elastic", prm);
  }

  /** Rigid, of density @p rho [kg/m³] (the nodes' masses). */
  inline std::shared_ptr<const IceImpact::Material::Interface>
  rigid(const double rho)
  {
    dealii::ParameterHandler prm;
    IceImpact::Material::declare_parameters(prm);
    prm.parse_input_from_string("subsection Material models\n  subsection rigid\n"
                                "    set Density = " + fmt(rho, 17) + "\n  end\nend\n");
    return IceImpact::Material::create("rigid", prm);
  }
} // namespace testing
