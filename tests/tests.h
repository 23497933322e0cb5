#pragma once

// Shared helpers of the IceImpact test programs (deal.II testsuite style):
// each program writes its findings to the file "output", which ctest compares
// with <name>.output, and exits non-zero if any check against an independent
// reference failed, so a failing check fails the run even before the diff.

#include <mpi.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace testing
{
  /**
   * The log file "output", opened by MPI rank 0 only: every other rank gets a
   * stream that was never opened and so discards what it is given. (Opening
   * the file on every rank truncated rank 0's lines whenever another rank
   * reached finish() later.)
   */
  inline std::ofstream &
  log()
  {
    static std::ofstream file = [] {
      int initialised = 0, rank = 0;
      MPI_Initialized(&initialised);
      if (initialised)
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      return rank == 0 ? std::ofstream("output") : std::ofstream();
    }();
    return file;
  }

  inline int &
  failures()
  {
    static int n = 0;
    return n;
  }

  /** Record one check; a failure is also shown on standard error. */
  inline void
  check(const bool ok, const std::string &what)
  {
    log() << (ok ? "OK    " : "FAILED ") << what << '\n';
    if (!ok)
      {
        ++failures();
        std::cerr << "FAILED " << what << std::endl;
      }
  }

  /** |value - reference| <= tolerance * |reference|. */
  inline bool
  relatively_close(const double value, const double reference, const double tolerance)
  {
    return std::abs(value - reference) <= tolerance * std::abs(reference);
  }

  /** A number with @p digits significant digits, for stable output. */
  inline std::string
  fmt(const double x, const int digits = 4)
  {
    std::ostringstream s;
    s << std::setprecision(digits) << (std::abs(x) < 1e-300 ? 0. : x);
    return s.str();
  }

  /** Close the log; the exit code of main. */
  inline int
  finish()
  {
    log() << (failures() == 0 ? "all checks passed" : "SOME CHECKS FAILED") << std::endl;
    return failures() == 0 ? 0 : 1;
  }
} // namespace testing
