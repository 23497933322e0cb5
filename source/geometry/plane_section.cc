#include <ice_impact/geometry/plane_section.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace IceImpact
{
  namespace Geometry
  {
    namespace
    {
      double
      tetrahedron_section_area(const std::array<dealii::Point<3>, 4> &t,
                               const std::array<double, 4> &          d,
                               const dealii::Tensor<1, 3> &           normal)
      {
        std::vector<dealii::Point<3>> points;
        constexpr unsigned int        edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
        for (const auto &e : edges)
          {
            const double a = d[e[0]], b = d[e[1]];
            if ((a < 0 && b >= 0) || (a >= 0 && b < 0))
              points.push_back(t[e[0]] + (a / (a - b)) * (t[e[1]] - t[e[0]]));
          }
        if (points.size() < 3)
          return 0.;
        // Order the (3 or 4) points around their centroid, then fan.
        dealii::Point<3> c;
        for (const auto &p : points)
          c += p / static_cast<double>(points.size());
        dealii::Tensor<1, 3> e0 = points[0] - c;
        if (e0.norm() == 0)
          return 0.;
        e0 /= e0.norm();
        const dealii::Tensor<1, 3> e1 = dealii::cross_product_3d(normal, e0);
        std::sort(points.begin(), points.end(), [&](const auto &p, const auto &q) {
          return std::atan2((p - c) * e1, (p - c) * e0) < std::atan2((q - c) * e1, (q - c) * e0);
        });
        double area = 0;
        for (unsigned int k = 1; k + 1 < points.size(); ++k)
          area += 0.5 * dealii::cross_product_3d(points[k] - points[0], points[k + 1] - points[0]).norm();
        return area;
      }
    } // namespace


    double
    hexahedron_section_area(const std::array<dealii::Point<3>, 8> &v,
                            const dealii::Point<3> &               point,
                            const dealii::Tensor<1, 3> &           normal)
    {
      std::array<double, 8> d;
      double                lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (unsigned int I = 0; I < 8; ++I)
        {
          d[I] = (v[I] - point) * normal;
          lo   = std::min(lo, d[I]);
          hi   = std::max(hi, d[I]);
        }
      if (lo >= 0 || hi < 0)
        return 0.;
      // Six tetrahedra around the diagonal 0-7 (deal.II lexicographic order).
      constexpr unsigned int tets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                                           {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
      double area = 0;
      for (const auto &t : tets)
        area += tetrahedron_section_area({{v[t[0]], v[t[1]], v[t[2]], v[t[3]]}},
                                         {{d[t[0]], d[t[1]], d[t[2]], d[t[3]]}}, normal);
      return area;
    }
  } // namespace Geometry
} // namespace IceImpact
