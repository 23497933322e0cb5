#include <ice_impact/geometry/surface_distance.h>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <cmath>
#include <iterator>
#include <limits>

namespace IceImpact
{
  namespace Geometry
  {
    namespace bg  = boost::geometry;
    namespace bgi = boost::geometry::index;
    using BoostPoint = bg::model::point<double, 3, bg::cs::cartesian>;
    using BoostBox   = bg::model::box<BoostPoint>;
    using BoxType    = BoostBox;
    using Entry      = std::pair<BoostBox, unsigned int>;

    struct SurfaceDistance::Index
    {
      bgi::rtree<Entry, bgi::quadratic<16>> tree;
    };


    SurfaceDistance::SurfaceDistance(const dealii::Triangulation<3> &            tria,
                                     const std::set<dealii::types::boundary_id> &held)
      : index(std::make_unique<Index>())
    {
      std::vector<Entry> entries;
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() && held.count(cell->face(f)->boundary_id()) == 0)
            {
              const auto             face = cell->face(f);
              const dealii::Point<3> c    = face->center();
              // Vertices 0,1,3,2 go round the face (lexicographic order).
              const unsigned int ring[4] = {0, 1, 3, 2};
              for (unsigned int k = 0; k < 4; ++k)
                {
                  const std::array<dealii::Point<3>, 3> t = {
                    {c, face->vertex(ring[k]), face->vertex(ring[(k + 1) % 4])}};
                  BoostPoint lo(t[0][0], t[0][1], t[0][2]), hi = lo;
                  for (const auto &v : t)
                    {
                      bg::set<0>(lo, std::min(bg::get<0>(lo), v[0]));
                      bg::set<1>(lo, std::min(bg::get<1>(lo), v[1]));
                      bg::set<2>(lo, std::min(bg::get<2>(lo), v[2]));
                      bg::set<0>(hi, std::max(bg::get<0>(hi), v[0]));
                      bg::set<1>(hi, std::max(bg::get<1>(hi), v[1]));
                      bg::set<2>(hi, std::max(bg::get<2>(hi), v[2]));
                    }
                  entries.emplace_back(BoostBox(lo, hi), triangles.size());
                  triangles.push_back(t);
                }
            }
      index->tree = bgi::rtree<Entry, bgi::quadratic<16>>(entries.begin(), entries.end());
    }


    SurfaceDistance::~SurfaceDistance() = default;


    double
    SurfaceDistance::operator()(const dealii::Point<3> &p) const
    {
      double           best = std::numeric_limits<double>::infinity();
      const BoostPoint q(p[0], p[1], p[2]);
      // A few nearest boxes give an upper bound d on the distance; every
      // triangle closer than d has its box within the cube of half-width d.
      std::vector<Entry> hits;
      index->tree.query(bgi::nearest(q, 8), std::back_inserter(hits));
      for (const auto &hit : hits)
        best = std::min(best, point_triangle_distance(p, triangles[hit.second]));
      if (!std::isfinite(best))
        return best;
      hits.clear();
      const BoxType window(BoostPoint(p[0] - best, p[1] - best, p[2] - best),
                           BoostPoint(p[0] + best, p[1] + best, p[2] + best));
      index->tree.query(bgi::intersects(window), std::back_inserter(hits));
      for (const auto &hit : hits)
        best = std::min(best, point_triangle_distance(p, triangles[hit.second]));
      return best;
    }


    double
    point_triangle_distance(const dealii::Point<3> &p, const std::array<dealii::Point<3>, 3> &t)
    {
      const dealii::Tensor<1, 3> ab = t[1] - t[0], ac = t[2] - t[0], ap = p - t[0];
      const double               d1 = ab * ap, d2 = ac * ap;
      if (d1 <= 0 && d2 <= 0)
        return p.distance(t[0]);
      const dealii::Tensor<1, 3> bp = p - t[1];
      const double               d3 = ab * bp, d4 = ac * bp;
      if (d3 >= 0 && d4 <= d3)
        return p.distance(t[1]);
      const double vc = d1 * d4 - d3 * d2;
      if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return p.distance(t[0] + (d1 / (d1 - d3)) * ab);
      const dealii::Tensor<1, 3> cp = p - t[2];
      const double               d5 = ab * cp, d6 = ac * cp;
      if (d6 >= 0 && d5 <= d6)
        return p.distance(t[2]);
      const double vb = d5 * d2 - d1 * d6;
      if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return p.distance(t[0] + (d2 / (d2 - d6)) * ac);
      const double va = d3 * d6 - d5 * d4;
      if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return p.distance(t[1] + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (t[2] - t[1]));
      const double denom = 1. / (va + vb + vc);
      return p.distance(t[0] + (vb * denom) * ab + (vc * denom) * ac);
    }
  } // namespace Geometry
} // namespace IceImpact
