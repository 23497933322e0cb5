#include <ice_impact/contact/node_to_surface.h>

#include "face_projection.h"

#include <cmath>

namespace IceImpact
{
  namespace Contact
  {
    /*
     * Closest point of the bilinear face x(ξ, η) = Σ N_a x_a to @p x
     * (Gauss-Newton from the centre), the unit normal there and the gap
     * g = (x - x(ξ, η))·n, and whether the projection lies on the face.
     */
    NodeToSurface::Projection
    NodeToSurface::project(const double *x, const double (&xa)[4][3])
    {
        constexpr double sxi[4] = {-1, 1, 1, -1}, seta[4] = {-1, -1, 1, 1};
        double           xi = 0, eta = 0, r[3], t1[3], t2[3];
        Projection       p;
        for (unsigned int iteration = 0; iteration < 5; ++iteration)
          {
            for (unsigned int d = 0; d < 3; ++d)
              r[d] = x[d], t1[d] = t2[d] = 0;
            for (unsigned int a = 0; a < 4; ++a)
              {
                const double N = 0.25 * (1 + sxi[a] * xi) * (1 + seta[a] * eta);
                for (unsigned int d = 0; d < 3; ++d)
                  {
                    r[d] -= N * xa[a][d];
                    t1[d] += 0.25 * sxi[a] * (1 + seta[a] * eta) * xa[a][d];
                    t2[d] += 0.25 * seta[a] * (1 + sxi[a] * xi) * xa[a][d];
                  }
              }
            const double a11 = t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2];
            const double a22 = t2[0] * t2[0] + t2[1] * t2[1] + t2[2] * t2[2];
            const double a12 = t1[0] * t2[0] + t1[1] * t2[1] + t1[2] * t2[2];
            const double b1  = r[0] * t1[0] + r[1] * t1[1] + r[2] * t1[2];
            const double b2  = r[0] * t2[0] + r[1] * t2[1] + r[2] * t2[2];
            const double det = a11 * a22 - a12 * a12;
            if (!(det > 0))
              break;
            const double dxi  = (a22 * b1 - a12 * b2) / det;
            const double deta = (a11 * b2 - a12 * b1) / det;
            xi                = std::clamp(xi + dxi, -2., 2.);
            eta               = std::clamp(eta + deta, -2., 2.);
            if (std::abs(dxi) + std::abs(deta) < 1e-10)
              break;
          }
        // Residual and tangents at the final (ξ, η).
        for (unsigned int d = 0; d < 3; ++d)
          r[d] = x[d], t1[d] = t2[d] = 0;
        for (unsigned int a = 0; a < 4; ++a)
          {
            p.N[a] = 0.25 * (1 + sxi[a] * xi) * (1 + seta[a] * eta);
            for (unsigned int d = 0; d < 3; ++d)
              {
                r[d] -= p.N[a] * xa[a][d];
                t1[d] += 0.25 * sxi[a] * (1 + seta[a] * eta) * xa[a][d];
                t2[d] += 0.25 * seta[a] * (1 + sxi[a] * xi) * xa[a][d];
              }
          }
        const double n[3] = {t1[1] * t2[2] - t1[2] * t2[1], t1[2] * t2[0] - t1[0] * t2[2],
                             t1[0] * t2[1] - t1[1] * t2[0]};
        const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        p.gap               = 0;
        for (unsigned int d = 0; d < 3; ++d)
          {
            p.normal[d] = length > 0 ? n[d] / length : 0.;
            p.gap += r[d] * p.normal[d];
          }
        constexpr double tolerance = 1e-2;
        p.inside = length > 0 && std::abs(xi) <= 1 + tolerance && std::abs(eta) <= 1 + tolerance;
        return p;
      }
  } // namespace Contact
} // namespace IceImpact
