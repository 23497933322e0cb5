#include <ice_impact/config.h>
#include <ice_impact/utilities/input_error.h>
#include <ice_impact/utilities/output_files.h>
#include <ice_impact/utilities/warnings.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace IceImpact
{
  void
  OutputSettings::declare_parameters(dealii::ParameterHandler &prm,
                                     const std::string &       default_directory)
  {
    const ScopedSubsection scope(prm, "Output");
    prm.declare_entry("Directory",
                      default_directory,
                      dealii::Patterns::FileName(dealii::Patterns::FileName::output),
                      "Folder for all results of this run (created if needed; "
                      "relative to the working directory).");
    prm.declare_entry("Overwrite existing output",
                      "false",
                      dealii::Patterns::Bool(),
                      "If false, a run refuses to start when the output folder "
                      "exists and is not empty, so that earlier results are "
                      "never replaced by accident.");
    prm.declare_entry("Plots",
                      "true",
                      dealii::Patterns::Bool(),
                      "Draw PNG plots at the end of the run (needs python3 with "
                      "matplotlib; without it a warning is printed and only the "
                      "CSV files are written).");
  }


  void
  OutputSettings::parse_parameters(dealii::ParameterHandler &prm)
  {
    const ScopedSubsection scope(prm, "Output");
    directory = prm.get("Directory");
    overwrite = prm.get_bool("Overwrite existing output");
    plots     = prm.get_bool("Plots");
    require(!directory.empty(), "Directory", "must not be empty");
  }


  void
  prepare_output_directory(const OutputSettings &settings)
  {
    namespace fs = std::filesystem;
    const fs::path dir(settings.directory);
    if (fs::exists(dir))
      {
        if (!fs::is_directory(dir))
          throw InputError("Output/Directory",
                           "'" + settings.directory +
                             "' exists and is not a directory");
        if (!fs::is_empty(dir) && !settings.overwrite)
          throw InputError("Output/Directory",
                           "'" + settings.directory +
                             "' already holds results of an earlier run; choose "
                             "another folder or set 'Overwrite existing output = "
                             "true'");
      }
    std::error_code error;
    fs::create_directories(dir, error);
    if (error)
      throw InputError("Output/Directory",
                       "cannot create '" + settings.directory +
                         "': " + error.message());
  }


  void
  write_file_atomically(const std::string &filename, const std::string &content)
  {
    const std::string temporary = filename + ".part";
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      out << content;
      out.close();
      if (!out)
        throw std::runtime_error("cannot write file '" + temporary + "'");
    }
    std::filesystem::rename(temporary, filename);
  }


  std::string
  shell_quote(const std::string &s)
  {
    std::string quoted = "'";
    for (const char c : s)
      quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
  }


  bool
  run_plot_script(const std::string &script, const std::string &arguments)
  {
    const std::string python = ICE_IMPACT_PYTHON;
    if (python.empty())
      {
        warn("no python3 with matplotlib was found when IceImpact was "
             "configured; plots are skipped (install python3-matplotlib and "
             "re-run cmake)");
        return false;
      }
    const std::string command = shell_quote(python) + " " +
                                shell_quote(std::string(ICE_IMPACT_SOURCE_DIR) +
                                            "/scripts/" + script) +
                                " " + arguments;
    if (std::system(command.c_str()) != 0)
      {
        warn("plot script '" + script + "' failed (command: " + command + ")");
        return false;
      }
    return true;
  }
} // namespace IceImpact
