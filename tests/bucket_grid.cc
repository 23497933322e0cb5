// The bucket grid of the node-to-surface search (contact/bucket_grid.h):
// every point's bucket lists every box that holds the point, in the order of
// the boxes, whatever the mix of box sizes. The reference is the brute-force
// test of every box. The mix is that of the FPSO segment: many small boxes
// (the 50 mm ice's faces), fewer large ones (the 225 mm hull's), one far
// away (a fragment flown off) and one much larger than the rest (a stretched
// face), so that the grid's limit of eight entries per box acts too.

#include <algorithm>
#include <random>
#include <vector>

#include "../source/contact/bucket_grid.h"
#include "tests.h"

using namespace IceImpact::Contact::BucketSearch;
using testing::check;

namespace
{
  Box
  box_at(const double x, const double y, const double z, const double size)
  {
    return {{x, y, z, x + size, y + size, z + size}};
  }

  bool
  holds(const Box &box, const double *x)
  {
    for (unsigned int d = 0; d < 3; ++d)
      if (x[d] < box[d] || x[d] > box[d + 3])
        return false;
    return true;
  }
} // namespace

int
main()
{
  std::mt19937                           rng(11);
  std::uniform_real_distribution<double> in_ice(0., 2.), in_hull(-10., 10.);
  std::vector<Box>                       boxes;
  for (unsigned int k = 0; k < 3000; ++k)
    boxes.push_back(box_at(in_ice(rng), in_ice(rng), in_ice(rng), 0.07));
  for (unsigned int k = 0; k < 600; ++k)
    boxes.push_back(box_at(in_hull(rng), in_hull(rng), 2.5, 0.46));
  boxes.push_back(box_at(60., 60., 60., 0.07));  // far away
  boxes.push_back(box_at(-3., -3., -3., 6.));     // large
  std::shuffle(boxes.begin(), boxes.end(), rng); // sizes interleaved in the order

  Box all = empty_box();
  for (const Box &box : boxes)
    {
      extend(all, &box[0]);
      extend(all, &box[3]);
    }
  const BucketGrid grid(boxes, all);
  check(grid.items.size() <= 8 * boxes.size() + 64,
        "at most eight entries per box (" + std::to_string(grid.items.size()) + " for " +
          std::to_string(boxes.size()) + ")");

  // Points inside every third box, just outside others, and anywhere.
  std::vector<std::array<double, 3>>     points;
  std::uniform_real_distribution<double> unit(0., 1.), anywhere(-12., 62.);
  unsigned int                           inside = 0;
  for (unsigned int k = 0; k < boxes.size(); ++k)
    if (k % 3 != 2)
      {
        const double grow = k % 3 == 0 ? 0. : 0.02; // inside, or up to 2 cm outside
        std::array<double, 3> x;
        for (unsigned int d = 0; d < 3; ++d)
          x[d] = boxes[k][d] - grow + unit(rng) * (boxes[k][d + 3] - boxes[k][d] + 2 * grow);
        points.push_back(x);
        inside += grow == 0.;
      }
  for (unsigned int k = 0; k < 2000; ++k)
    points.push_back({{anywhere(rng), anywhere(rng), anywhere(rng)}});

  unsigned int missing = 0, unordered = 0, listed = 0, holding = 0;
  for (const auto &x : points)
    {
      const unsigned int        b = grid.bucket_of(x.data());
      std::vector<unsigned int> in_bucket(grid.items.begin() + grid.offsets[b],
                                          grid.items.begin() + grid.offsets[b + 1]);
      listed += in_bucket.size();
      unordered += !std::is_sorted(in_bucket.begin(), in_bucket.end());
      for (unsigned int k = 0; k < boxes.size(); ++k)
        if (holds(boxes[k], x.data()))
          {
            ++holding;
            missing += !std::binary_search(in_bucket.begin(), in_bucket.end(), k);
          }
    }
  check(holding >= inside, "the points are held by boxes (" + std::to_string(holding) +
                             " point-box pairs for " + std::to_string(points.size()) + " points)");
  check(missing == 0, "every box that holds a point is listed in the point's bucket (" +
                        std::to_string(missing) + " missing)");
  check(unordered == 0, "each bucket lists its boxes in their order");
  // The lists are short: the cells are sized by the mean box, not by the
  // largest, and the far box does not stretch them (a dense grid bounded
  // by the box count would: 180 boxes per list).
  check(listed < 20 * points.size(), "a point's bucket lists few boxes (" +
                                       std::to_string(double(listed) / points.size()) +
                                       " on average)");
  return testing::finish();
}
