#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace IceImpact
{
  /**
   * Declare every parameter of ice-impact: the run mode, the output
   * settings, the temperature profile, every material model and every
   * mode's own subsection.
   */
  void
  declare_parameters(dealii::ParameterHandler &prm);

  /**
   * The command line of the ice-impact executables: --help,
   * --print-parameters, --version, or a parameter file to run. If
   * @p forced_mode is not empty, the file's 'Mode' entry is overridden
   * (ice-impact-material forces "material point"). Returns the exit code;
   * every error is reported with a clear message, never as a crash.
   */
  int
  run_command_line(int                argc,
                   char **            argv,
                   const std::string &program_name,
                   const std::string &forced_mode);
} // namespace IceImpact
