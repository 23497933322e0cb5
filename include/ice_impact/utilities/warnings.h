#pragma once

#include <functional>
#include <string>

namespace IceImpact
{
  /**
   * Warnings from the libraries (e.g. a temperature outside the yield
   * table). They go to a replaceable sink, so that an MPI program prints
   * them on one rank only and tests can capture them.
   */
  using WarningSink = std::function<void(const std::string &)>;

  /** Emit a warning through the current sink (default: standard error). */
  void
  warn(const std::string &message);

  /** Replace the sink; returns the previous one. */
  WarningSink
  set_warning_sink(const WarningSink &sink);
} // namespace IceImpact
