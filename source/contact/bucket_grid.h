#pragma once

// Axis-aligned boxes and the uniform bucket grid over them by which the
// node-to-surface search (node_to_surface.cc) finds a node's candidate faces.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace IceImpact
{
  namespace Contact
  {
    namespace BucketSearch
    {
      using Box = std::array<double, 6>; // low x, y, z, high x, y, z

      inline Box
      empty_box()
      {
        const double inf = std::numeric_limits<double>::infinity();
        return {{inf, inf, inf, -inf, -inf, -inf}};
      }

      inline void
      extend(Box &box, const double *x)
      {
        for (unsigned int d = 0; d < 3; ++d)
          {
            box[d]     = std::min(box[d], x[d]);
            box[d + 3] = std::max(box[d + 3], x[d]);
          }
      }

      inline bool
      overlap(const Box &a, const Box &b, const double reach)
      {
        for (unsigned int d = 0; d < 3; ++d)
          if (a[d] - reach > b[d + 3] || b[d] - reach > a[d + 3])
            return false;
        return true;
      }

      /**
       * A uniform grid of cubic cells over @p all, hashed into buckets; each
       * bucket lists the boxes that overlap one of its cells, once and in the
       * order of @p boxes (bucket b's are items[offsets[b]], ...,
       * items[offsets[b + 1] - 1]). A bucket may also hold boxes of other
       * cells that share its hash: a point's list is a superset of the boxes
       * that hold it, to be tested.
       *
       * The cell edge is the mean extent of the boxes, so that a point's
       * bucket lists the boxes near it and few others; a box larger than a
       * cell is listed for each cell it overlaps, and the edge grows until
       * there are at most eight such entries per box (a few stretched faces
       * do not make the lists long). Cells are hashed rather than stored, so
       * bodies far apart or a fragment flown off cost nothing. (Sized by the
       * largest box, with at most 64 cells a side of a dense grid, the 35 m
       * FPSO segment got 0.5 m cells, whose lists held hundreds of the 50 mm
       * ice's faces; test bucket_grid.)
       */
      struct BucketGrid
      {
        BucketGrid(const std::vector<Box> &boxes, const Box &all)
          : all(all)
        {
          for (const auto &box : boxes)
            edge += std::max({box[3] - box[0], box[4] - box[1], box[5] - box[2]});
          if (!boxes.empty())
            edge /= boxes.size();
          double extent = 0;
          for (unsigned int d = 0; d < 3; ++d)
            extent = std::max(extent, all[d + 3] - all[d]);
          // Degenerate boxes (or none): cells that still divide the extent.
          edge = std::max(edge, extent * 1e-6);
          if (!(edge > 0))
            edge = 1;
          const double most  = 8. * boxes.size() + 64;
          double       count = 0;
          for (;;)
            {
              count = 0;
              for (const auto &box : boxes)
                {
                  double cells = 1;
                  for (unsigned int d = 0; d < 3; ++d)
                    cells *= cell_of(box[d + 3], d) - cell_of(box[d], d) + 1;
                  count += cells;
                }
              if (count <= most)
                break;
              edge *= std::max(1.01, std::cbrt(count / most));
            }
          for (unsigned int d = 0; d < 3; ++d)
            n[d] = cell_of(all[d + 3], d) + 1;
          mask = 1;
          while (mask < 2 * count)
            mask *= 2;
          --mask;

          // Two passes: count, then fill; a box whose cells share a bucket
          // is listed there once (its entries are consecutive).
          const unsigned int n_buckets = mask + 1;
          offsets.assign(n_buckets + 2, 0); // bucket n_buckets: outside, empty
          std::vector<unsigned int> last(n_buckets);
          for (int pass = 0; pass < 2; ++pass)
            {
              std::fill(last.begin(), last.end(), std::numeric_limits<unsigned int>::max());
              std::vector<unsigned int> fill(offsets.begin(), offsets.end() - 1);
              for (unsigned int k = 0; k < boxes.size(); ++k)
                for (auto i = cell_of(boxes[k][0], 0); i <= cell_of(boxes[k][3], 0); ++i)
                  for (auto j = cell_of(boxes[k][1], 1); j <= cell_of(boxes[k][4], 1); ++j)
                    for (auto l = cell_of(boxes[k][2], 2); l <= cell_of(boxes[k][5], 2); ++l)
                      {
                        const unsigned int b = hash(i, j, l);
                        if (last[b] == k)
                          continue;
                        last[b] = k;
                        if (pass == 0)
                          ++offsets[b + 1];
                        else
                          items[fill[b]++] = k;
                      }
              if (pass == 0)
                {
                  for (unsigned int b = 0; b + 1 < offsets.size(); ++b)
                    offsets[b + 1] += offsets[b];
                  items.resize(offsets.back());
                }
            }
        }

        /** The cell index along direction @p d of coordinate @p x (inside @p all). */
        std::int64_t
        cell_of(const double x, const unsigned int d) const
        {
          return std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((x - all[d]) / edge)));
        }

        /** The bucket that holds the point @p x (an empty one outside the grid). */
        unsigned int
        bucket_of(const double *x) const
        {
          std::int64_t c[3];
          for (unsigned int d = 0; d < 3; ++d)
            {
              if (!(x[d] >= all[d] && x[d] <= all[d + 3]))
                return mask + 1;
              c[d] = std::min(cell_of(x[d], d), n[d] - 1);
            }
          return hash(c[0], c[1], c[2]);
        }

        Box                       all;
        double                    edge = 0;
        std::int64_t              n[3];
        std::vector<unsigned int> offsets, items;

      private:
        unsigned int
        hash(const std::int64_t i, const std::int64_t j, const std::int64_t l) const
        {
          // Teschner et al. (2003), spatial hashing for collision detection.
          const std::uint64_t h = (static_cast<std::uint64_t>(i) * 73856093u) ^
                                  (static_cast<std::uint64_t>(j) * 19349663u) ^
                                  (static_cast<std::uint64_t>(l) * 83492791u);
          return static_cast<unsigned int>(h & mask);
        }

        std::uint64_t mask = 0;
      };
    } // namespace BucketSearch
  }   // namespace Contact
} // namespace IceImpact
