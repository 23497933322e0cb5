#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace IceImpact
{
  /**
   * Declare every parameter of ice-impact: the run mode, the output
   * settings and every mode's own subsection, with a subsection
   * 'Bodies/<name>' for each of @p body_names.
   */
  void
  declare_parameters(dealii::ParameterHandler &       prm,
                     const std::vector<std::string> &body_names = {"iceberg"});

  /**
   * Declare every parameter, with the bodies that @p input names in
   * 'Bodies/Names', and read @p input: a parameter file (@p is_file) or
   * the text of one.
   */
  void
  read_parameters(dealii::ParameterHandler &prm, const std::string &input, const bool is_file);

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
