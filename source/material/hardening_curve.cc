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


    template <typename Number>
    Number
    HardeningCurve::yield_stress(const Number &e) const
    {
      // Segment k holds e from strains[k] on (beyond the last point the
      // last segment continues): lane by lane the last k with e past it.
      Number sigma = stresses[0] + slope(0) * (e - strains[0]);
      for (unsigned int k = 1; k + 1 < strains.size(); ++k)
        sigma = lane_select(e > strains[k], Number(stresses[k] + slope(k) * (e - strains[k])), sigma);
      return sigma;
    }


    template <typename Number>
    Number
    HardeningCurve::plastic_increment(const Number &q_trial, const Number &e_n, const double G) const
    {
      // From the segment of e_n on, the first segment k whose root
      // e of q_trial - 3G (e - e_n) = σ_k + H_k (e - e_k) lies on it (the
      // last takes any root). Each lane takes its own segment.
      using Mask           = typename Lanes<Number>::Mask;
      const unsigned int last = strains.size() - 2;
      Mask               done(false);
      Number             increment(0.);
      for (unsigned int k = 0; k <= last; ++k)
        {
          const double H = slope(k);
          const Number e = (q_trial + 3. * G * e_n - stresses[k] + H * strains[k]) / (3. * G + H);
          const Mask   here =
            k == last ? Mask(!done) : Mask(!done && e_n < strains[k + 1] && e <= strains[k + 1]);
          increment = lane_select(here, Number(e - e_n), increment);
          done      = done || here;
        }
      return increment;
    }


    template double HardeningCurve::yield_stress(const double &) const;
    template SimdLanes HardeningCurve::yield_stress(const SimdLanes &) const;
    template double HardeningCurve::plastic_increment(const double &, const double &, double) const;
    template SimdLanes HardeningCurve::plastic_increment(const SimdLanes &, const SimdLanes &, double) const;
  } // namespace Material
} // namespace IceImpact
