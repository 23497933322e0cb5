#pragma once

// Cell sizes of a mesh direction graded away from a contact, shared by the
// Hertz tests: uniform h0 from 0 up to 'fine', then each cell 1.25 times the
// last, until 'length' (the last cell cut to fit).

#include <algorithm>
#include <vector>

namespace testing
{
  inline std::vector<double>
  graded_steps(const double h0, const double fine, const double length)
  {
    std::vector<double> steps;
    double              x = 0, h = h0;
    while (x + 1e-12 < length)
      {
        if (x >= fine)
          h *= 1.25;
        const double step = std::min(h, length - x);
        steps.push_back(step);
        x += step;
      }
    return steps;
  }
} // namespace testing
