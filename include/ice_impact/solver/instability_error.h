#pragma once

#include <stdexcept>
#include <string>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Thrown when the run becomes unstable (NaN, an inverted element, an
     * energy blow-up): what went wrong, in which step, at what time and
     * where. The message names all of them and a remedy.
     */
    class InstabilityError : public std::runtime_error
    {
    public:
      /**
       * @p cell: "body 'b', component 'c', reference position (x, y, z)" or
       * empty; @p remedy: what to change.
       */
      InstabilityError(const std::string &cause, const unsigned int step, const double time,
                       const std::string &cell, const std::string &remedy);

      std::string  cause;
      unsigned int step; ///< the step that failed (the last good state is step - 1)
      double       time; ///< its end time [s]
      std::string  cell;
    };
  } // namespace Solver
} // namespace IceImpact
