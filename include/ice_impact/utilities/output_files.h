#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace IceImpact
{
  /**
   * Where a run writes its results, and whether it may replace an earlier
   * run's results (declared in subsection "Output").
   */
  struct OutputSettings
  {
    std::string directory = "output";
    bool        overwrite = false;
    bool        plots     = true;

    static void
    declare_parameters(dealii::ParameterHandler &prm,
                       const std::string &       default_directory);
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * Create the output directory. An existing, non-empty directory is an
   * error unless overwriting was asked for: a run never silently replaces
   * another run's results.
   */
  void
  prepare_output_directory(const OutputSettings &settings);

  /**
   * Write @p content to @p filename through a temporary file and a rename,
   * so that a reader (or a crash) never sees a half-written file.
   */
  void
  write_file_atomically(const std::string &filename, const std::string &content);

  /**
   * Run scripts/@p script with the plotting Python found at configure time
   * and @p arguments (already quoted as needed). Returns false, with a
   * warning, if no such Python exists or the script failed.
   */
  bool
  run_plot_script(const std::string &script, const std::string &arguments);

  /** Quote @p s for a POSIX shell. */
  std::string
  shell_quote(const std::string &s);
} // namespace IceImpact
