#pragma once

// Axis-aligned boxes and the uniform bucket grid over them by which the
// node-to-surface search (node_to_surface.cc) finds a node's candidate faces.

#include <algorithm>
#include <array>
#include <cmath>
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
       * A uniform grid of cubic buckets over @p all, the size of the
       * largest of @p boxes but at most 64 buckets a side; each bucket lists
       * the boxes that overlap it (bucket b's are items[offsets[b]],
       * ..., items[offsets[b + 1] - 1]).
       */
      struct BucketGrid
      {
        BucketGrid(const std::vector<Box> &boxes, const Box &all)
          : all(all)
        {
          double extent = 0;
          for (unsigned int d = 0; d < 3; ++d)
            extent = std::max(extent, all[d + 3] - all[d]);
          for (const auto &box : boxes)
            for (unsigned int d = 0; d < 3; ++d)
              bucket = std::max(bucket, box[d + 3] - box[d]);
          bucket = std::max(bucket, extent / 64);
          for (unsigned int d = 0; d < 3; ++d)
            n[d] = std::max(1u, static_cast<unsigned int>(std::ceil((all[d + 3] - all[d]) / bucket)));
          offsets.assign(n[0] * n[1] * n[2] + 1, 0);
          // Two passes: count, then fill.
          for (int pass = 0; pass < 2; ++pass)
            {
              std::vector<unsigned int> fill(offsets.begin(), offsets.end() - 1);
              for (unsigned int k = 0; k < boxes.size(); ++k)
                for (unsigned int i = index_of(boxes[k][0], 0); i <= index_of(boxes[k][3], 0); ++i)
                  for (unsigned int j = index_of(boxes[k][1], 1); j <= index_of(boxes[k][4], 1); ++j)
                    for (unsigned int l = index_of(boxes[k][2], 2); l <= index_of(boxes[k][5], 2); ++l)
                      {
                        const unsigned int b = (l * n[1] + j) * n[0] + i;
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

        /** The bucket index along direction @p d of coordinate @p x (clamped to the grid). */
        unsigned int
        index_of(const double x, const unsigned int d) const
        {
          const int i = static_cast<int>(std::floor((x - all[d]) / bucket));
          return static_cast<unsigned int>(std::clamp(i, 0, static_cast<int>(n[d]) - 1));
        }

        /** The bucket that holds the point @p x. */
        unsigned int
        bucket_of(const double *x) const
        {
          return (index_of(x[2], 2) * n[1] + index_of(x[1], 1)) * n[0] + index_of(x[0], 0);
        }

        Box                       all;
        double                    bucket = 0;
        unsigned int              n[3];
        std::vector<unsigned int> offsets, items;
      };
    } // namespace BucketSearch
  }   // namespace Contact
} // namespace IceImpact
