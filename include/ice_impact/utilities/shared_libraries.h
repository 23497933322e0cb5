#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace IceImpact
{
  /**
   * Plugins that load without rebuilding the program (as ASPECT's
   * "Additional shared libraries"): a shared library whose translation
   * units register material models, shapes, temperature profiles or
   * contact interfaces with the ICE_IMPACT_REGISTER_* macros adds them to
   * the registries when it is loaded, so it must be loaded before the
   * parameters are declared. doc/extending.md, "Plugins in a shared
   * library".
   */
  void
  declare_shared_libraries(dealii::ParameterHandler &prm);

  /**
   * The libraries listed in the top-level entry 'Additional shared
   * libraries' of @p input (a file name, or the text itself if
   * @p is_file is false). A relative path is taken relative to the folder
   * of the parameter file, then to the working directory.
   */
  std::vector<std::string>
  listed_shared_libraries(const std::string &input, bool is_file);

  /**
   * dlopen() each library of @p input's 'Additional shared libraries'
   * (once per process); a missing or broken library is an InputError that
   * names the entry, the file and the loader's reason.
   */
  void
  load_shared_libraries(const std::string &input, bool is_file);
} // namespace IceImpact
