#include <ice_impact/utilities/input_error.h>
#include <ice_impact/utilities/shared_libraries.h>

#include <dlfcn.h>

#include <filesystem>
#include <set>
#include <sstream>

namespace IceImpact
{
  namespace
  {
    const char *const entry = "Additional shared libraries";

    std::string
    trimmed(const std::string &text)
    {
      const auto first = text.find_first_not_of(" \t");
      if (first == std::string::npos)
        return "";
      return text.substr(first, text.find_last_not_of(" \t") - first + 1);
    }
  } // namespace


  void
  declare_shared_libraries(dealii::ParameterHandler &prm)
  {
    prm.declare_entry(entry, "", dealii::Patterns::Anything(),
                      "Comma-separated shared libraries (.so) to load before the "
                      "parameters are read: plugins that register material models, "
                      "shapes, temperature profiles or contact interfaces by name, "
                      "which then appear in the parameter file like the built-in ones "
                      "(doc/extending.md, 'Plugins in a shared library'). A relative "
                      "path is taken relative to the folder of the parameter file, then "
                      "to the working directory.");
  }


  std::vector<std::string>
  listed_shared_libraries(const std::string &input, const bool is_file)
  {
    dealii::ParameterHandler prm;
    declare_shared_libraries(prm);
    if (is_file)
      prm.parse_input(input, "", /*skip_undefined=*/true);
    else
      prm.parse_input_from_string(input, "", /*skip_undefined=*/true);

    const std::filesystem::path folder =
      is_file ? std::filesystem::absolute(input).parent_path() : std::filesystem::current_path();
    std::vector<std::string> libraries;
    std::istringstream       list(prm.get(entry));
    for (std::string item; std::getline(list, item, ',');)
      {
        const std::filesystem::path name = trimmed(item);
        if (name.empty())
          continue;
        std::filesystem::path path = name;
        if (name.is_relative())
          path = std::filesystem::exists(folder / name) ? folder / name : std::filesystem::absolute(name);
        if (!std::filesystem::is_regular_file(path))
          throw InputError(entry, "the library '" + name.string() + "' does not exist (looked for " +
                                    (folder / name).string() +
                                    (name.is_relative() ? " and " + std::filesystem::absolute(name).string() :
                                                          std::string()) +
                                    ")");
        libraries.push_back(std::filesystem::canonical(path).string());
      }
    return libraries;
  }


  void
  load_shared_libraries(const std::string &input, const bool is_file)
  {
    static std::set<std::string> loaded;
    for (const std::string &library : listed_shared_libraries(input, is_file))
      {
        if (loaded.count(library))
          continue;
        // RTLD_NOW: an unresolved symbol is reported here, with the file,
        // not as a crash in the middle of a run. RTLD_GLOBAL: plugins may
        // build on each other.
        if (dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL) == nullptr)
          {
            const char *reason = dlerror();
            throw InputError(entry, "cannot load '" + library + "': " +
                                      (reason ? std::string(reason) : "unknown reason"));
          }
        loaded.insert(library);
      }
  }
} // namespace IceImpact
