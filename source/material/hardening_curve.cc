#include <ice_impact/material/hardening_curve.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace Material
  {
    HardeningCurve::HardeningCurve(const double yield_stress, const double tangent_modulus)
      : strains{0., 1.}
      , stresses{yield_stress, yield_stress + tangent_modulus}
    {}


    HardeningCurve::HardeningCurve(const std::vector<std::vector<double>> &rows,
                                   const std::string &                     entry)
    {
      require(rows.size() >= 2, entry, "needs at least two rows 'plastic strain, yield stress'");
      require(rows[0][0] == 0., entry, "the first row must be at plastic strain 0");
      for (unsigned int i = 0; i < rows.size(); ++i)
        {
          require(rows[i].size() == 2, entry, "each row needs 2 numbers");
          require(rows[i][1] > 0, entry,
                  "yield stress must be positive (row " + std::to_string(i + 1) + ")");
          if (i > 0)
            {
              require(rows[i][0] > rows[i - 1][0], entry,
                      "plastic strains must increase strictly (row " +
                        std::to_string(i + 1) + ")");
              require(rows[i][1] >= rows[i - 1][1], entry,
                      "yield stress must not decrease (row " + std::to_string(i + 1) +
                        "); softening is not supported");
            }
          strains.push_back(rows[i][0]);
          stresses.push_back(rows[i][1]);
        }
    }


    double
    HardeningCurve::slope(const unsigned int segment) const
    {
      return (stresses[segment + 1] - stresses[segment]) /
             (strains[segment + 1] - strains[segment]);
    }


    double
    HardeningCurve::yield_stress(const double e) const
    {
      unsigned int k = 0;
      while (k + 2 < strains.size() && e > strains[k + 1])
        ++k;
      return stresses[k] + slope(k) * (e - strains[k]);
    }


    double
    HardeningCurve::plastic_increment(const double q_trial,
                                      const double e_n,
                                      const double G) const
    {
      unsigned int k = 0;
      while (k + 2 < strains.size() && e_n >= strains[k + 1])
        ++k;
      // Walk forward while the solution lies beyond the current segment.
      for (;; ++k)
        {
          const double H = slope(k);
          // On segment k: q_trial - 3G (e - e_n) = σ_k + H (e - e_k).
          const double e = (q_trial + 3. * G * e_n - stresses[k] + H * strains[k]) / (3. * G + H);
          const bool last = (k + 2 >= strains.size());
          if (last || e <= strains[k + 1])
            return e - e_n;
        }
    }
  } // namespace Material
} // namespace IceImpact
