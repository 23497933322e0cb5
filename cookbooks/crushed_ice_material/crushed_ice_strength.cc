// Cookbook check: the crushed-ice plugin, loaded through the parameter
// entry 'Additional shared libraries', yields in triaxial compression at
// the Mohr-Coulomb strength sigma_1 = 2 c cos(phi) / (1 - sin(phi)) +
// p_conf (1 + sin(phi)) / (1 - sin(phi)) (independent closed form), keeps
// it (no failure, residual strength), and a missing or broken library is
// refused with the entry and the file named.
#include <deal.II/base/parameter_handler.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/material_point/driver.h>
#include <ice_impact/material_point/load_path.h>
#include <ice_impact/utilities/input_error.h>
#include <ice_impact/utilities/shared_libraries.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace IceImpact;

int
main(int argc, char **argv)
{
  if (argc != 2)
    {
      std::cerr << "usage: crushed_ice_strength LIBRARY.so\n";
      return 2;
    }
  bool ok = true;
  const auto check = [&](const bool pass, const std::string &what) {
    std::cout << (pass ? "ok   " : "FAIL ") << what << '\n';
    ok = ok && pass;
  };

  try
    {
      load_shared_libraries("set Additional shared libraries = /no/such/libplugin.so\n", false);
      check(false, "a missing library is refused");
    }
  catch (const InputError &error)
    {
      check(error.entry_path() == "Additional shared libraries" &&
              std::string(error.what()).find("/no/such/libplugin.so") != std::string::npos,
            "a missing library is refused, naming the entry and the file: " +
              std::string(error.reason()));
    }

  {
    std::ofstream("libbroken.so") << "not a shared library\n";
    try
      {
        load_shared_libraries("set Additional shared libraries = libbroken.so\n", false);
        check(false, "a broken library is refused");
      }
    catch (const InputError &error)
      {
        check(error.entry_path() == "Additional shared libraries" &&
                error.reason().find("cannot load") != std::string::npos &&
                error.reason().find("libbroken.so") != std::string::npos,
              "a broken library is refused, naming the entry, the file and the loader's reason: " +
                error.reason());
      }
  }

  check(!Material::Registry::has("crushed ice"), "'crushed ice' is not known before loading");
  load_shared_libraries(std::string("set Additional shared libraries = ") + argv[1] + "\n", false);
  check(Material::Registry::has("crushed ice"), "'crushed ice' is registered by the library");

  const double c = 0.5e6, phi_deg = 30, phi = phi_deg * M_PI / 180;
  dealii::ParameterHandler prm;
  Material::declare_parameters(prm);
  prm.enter_subsection("Material models");
  prm.enter_subsection("crushed ice");
  prm.set("Cohesion", c);
  prm.set("Friction angle", phi_deg);
  prm.leave_subsection();
  prm.leave_subsection();
  const auto model = Material::create("crushed ice", prm);

  std::cout << std::setprecision(5);
  for (const double p_conf : {0., 2e6, 5e6})
    {
      MaterialPoint::PathSegment confine{}, shorten{};
      confine.control.fill(MaterialPoint::Control::stress);
      shorten.control.fill(MaterialPoint::Control::stress);
      for (unsigned int d = 0; d < 3; ++d)
        confine.increment[d] = -p_conf;
      confine.n_steps      = 10;
      shorten.control[0]   = MaterialPoint::Control::strain;
      shorten.increment[0] = -0.01;
      shorten.n_steps      = 200;
      Material::PointState initial;
      initial.temperature = -10;
      const auto records  = MaterialPoint::Driver(*model).run(
        p_conf > 0 ? std::vector<MaterialPoint::PathSegment>{confine, shorten} :
                     std::vector<MaterialPoint::PathSegment>{shorten},
        initial);
      const double expected = 2 * c * std::cos(phi) / (1 - std::sin(phi)) +
                              p_conf * (1 + std::sin(phi)) / (1 - std::sin(phi));
      const double final_axial = -records.back().state.stress[0][0];
      check(std::abs(final_axial - expected) <= 1e-6 * expected &&
              records.back().failure == Material::FailureMode::none,
            "p_conf = " + std::to_string(p_conf / 1e6) + " MPa: residual axial stress " +
              std::to_string(final_axial / 1e6) + " MPa, Mohr-Coulomb " +
              std::to_string(expected / 1e6) + " MPa, no failure");
    }
  return ok ? 0 : 1;
}
