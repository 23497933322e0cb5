#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/vector.h>
#include <deal.II/optimization/solver_bfgs.h>

#include <ice_impact/geometry/triangle_quad_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace IceImpact
{
  namespace Geometry
  {
    namespace
    {
      using P2 = dealii::Point<2>;

      /** Area, longest edge and convexity of a quadrilateral (counterclockwise). */
      struct CellShape
      {
        double area    = 0;
        double longest = 0;
        bool   convex  = true;
      };

      CellShape
      shape_of(const std::array<P2, 4> &x)
      {
        CellShape s;
        for (unsigned int i = 0; i < 4; ++i)
          {
            const P2 &a = x[i], &b = x[(i + 1) % 4], &c = x[(i + 2) % 4];
            s.area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
            s.longest = std::max(s.longest, std::hypot(b[0] - a[0], b[1] - a[1]));
            s.convex  = s.convex && (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) > 0;
          }
        return s;
      }

      /**
       * One ring of the plan: @p cells segments along each side of its outer
       * triangle of side @p side, and whether each side holds a diamond.
       */
      struct Ring
      {
        unsigned int cells;
        double       side;
        bool         diamond;
      };

      /**
       * The rings from the surface (2n segments per side) to the central
       * triangle of two segments per side, chosen to keep the segment length
       * t = side / cells of every ring after the first (and, for the centre,
       * t / 1.5: its three cells span a half side by a third of the height)
       * as close as possible to @p target in the worst ring (the smallest
       * max |ln(t / target)|, depth-first with pruning). A ring with corner
       * cells of side t leaves an inner triangle of side s - 3t with 2
       * segments fewer per side, 4 fewer with a diamond; four segments
       * cannot be closed and so are never planned.
       */
      std::vector<Ring>
      plan_rings(const unsigned int outer_cells, const double side, const double target)
      {
        std::vector<Ring> path, best;
        double            best_worst = std::numeric_limits<double>::infinity();
        const auto        search     = [&](const auto &self, const unsigned int c, const double s,
                                    const double worst) -> void {
          if (worst >= best_worst)
            return;
          if (c == 2)
            {
              const double w = std::max(worst, std::abs(std::log(s / 2 / 1.5 / target)));
              if (w < best_worst)
                {
                  best_worst = w;
                  best       = path;
                }
              return;
            }
          const double t = s / c;
          const double w = path.empty() ? worst : std::max(worst, std::abs(std::log(t / target)));
          // The surface ring has no diamond: its outer points lie on the faces.
          for (const bool diamond : path.empty() ? std::vector<bool>{false} : std::vector<bool>{true, false})
            {
              const unsigned int next = c - 2 - (diamond ? 2 : 0);
              if (next != 2 && next < 6)
                continue;
              path.push_back({c, s, diamond});
              self(self, next, s - 3 * t, w);
              path.pop_back();
            }
        };
        search(search, outer_cells, side, 0.);
        return best;
      }

      /**
       * Where a ring's inner points lie along each inner side (0 to the
       * side's length), from the outer ones @p xs: the outer points between
       * the corner rhombi projected onto the inner side (its corner lies
       * 1.5 d along from the outer one, d = xs[1]) and stretched to its
       * length; with a diamond, the points on either side of its apex (under
       * its middle outer point) stretched to it.
       */
      std::vector<double>
      inner_positions(const std::vector<double> &xs, const Ring &ring)
      {
        const double        d = xs[1], inner_side = ring.side - 3 * d;
        const unsigned int  m = ring.cells - 2;
        std::vector<double> o(m + 1);
        for (unsigned int j = 0; j <= m; ++j)
          o[j] = xs[j + 1] - 1.5 * d;
        std::vector<double> inner_xs;
        const unsigned int  J = (m - 2) / 2; // the diamond's first outer segment
        if (!ring.diamond)
          for (unsigned int j = 0; j <= m; ++j)
            inner_xs.push_back((o[j] - o[0]) / (o[m] - o[0]) * inner_side);
        else
          {
            const double apex = o[J + 1];
            for (unsigned int j = 0; j < J; ++j)
              inner_xs.push_back((o[j] - o[0]) / (o[J] - o[0]) * apex);
            inner_xs.push_back(apex);
            for (unsigned int j = J + 3; j <= m; ++j)
              inner_xs.push_back(apex + (o[j] - o[J + 2]) / (o[m] - o[J + 2]) * (inner_side - apex));
          }
        return inner_xs;
      }


      /** Points, cells and the rings' loops of the ring mesh before its points are optimised. */
      struct RingTopology
      {
        QuadMesh2                 mesh;
        std::vector<bool>         on_boundary;
      };

      /**
       * The rings' points and cells. Each ring: a rhombus at every corner
       * (sides t, as the last segments of the outer loop), then along each
       * side a row of cells between the outer loop and the inner triangle,
       * whose points are the outer ones projected onto it and stretched to
       * its length; a diamond (a cell with two outer segments and one inner
       * point, five cells at that point) in the middle of the side takes
       * two segments out, the points on either side stretched to it. The
       * centre: three cells from the corners through the midpoints to the
       * centroid.
       */
      RingTopology
      ring_topology(const std::array<P2, 3> &P, const std::vector<Ring> &rings)
      {
        RingTopology top;
        auto &       points = top.mesh.points;
        auto &       cells  = top.mesh.cells;
        const double L      = P[0].distance(P[1]);
        const P2     G      = (P[0] + P[1] + P[2]) / 3.;
        const auto   corner = [&](const double s, const unsigned int k) {
          return P2(G + s / L * (P[k] - G));
        };
        const auto add = [&](const P2 &p) {
          points.push_back(p);
          return static_cast<unsigned int>(points.size() - 1);
        };
        // The loop of side s with the points at distances xs (0 = xs[0] <
        // ... < xs.back() = s) along each side: per side k, its point
        // indices from corner k to corner k + 1.
        using Loop = std::array<std::vector<unsigned int>, 3>;
        const auto make_loop = [&](const double s, const std::vector<double> &xs) {
          std::array<unsigned int, 3> corners;
          for (unsigned int k = 0; k < 3; ++k)
            corners[k] = add(corner(s, k));
          Loop loop;
          for (unsigned int k = 0; k < 3; ++k)
            {
              const P2 a = corner(s, k), b = corner(s, (k + 1) % 3);
              loop[k].push_back(corners[k]);
              for (unsigned int j = 1; j + 1 < xs.size(); ++j)
                loop[k].push_back(add(a + xs[j] / s * (b - a)));
              loop[k].push_back(corners[(k + 1) % 3]);
            }
          return loop;
        };

        std::vector<double> xs(rings.front().cells + 1);
        for (unsigned int j = 0; j < xs.size(); ++j)
          xs[j] = L * j / rings.front().cells;
        Loop outer = make_loop(L, xs);
        top.on_boundary.assign(points.size(), true);
        for (const Ring &ring : rings)
          {
            const double       d = xs[1], inner_side = ring.side - 3 * d;
            const unsigned int m = ring.cells - 2;
            const std::vector<double> inner_xs = inner_positions(xs, ring);
            const unsigned int        J        = (m - 2) / 2; // the diamond's first outer segment
            const Loop inner = make_loop(inner_side, inner_xs);
            top.on_boundary.resize(points.size(), false);
            for (unsigned int k = 0; k < 3; ++k)
              {
                const auto &O = outer[k], &I = inner[k], &before = outer[(k + 2) % 3];
                cells.push_back({{O[0], O[1], I[0], before[before.size() - 2]}});
                const auto strip = [&](const unsigned int a, const unsigned int b) {
                  cells.push_back({{O[1 + a], O[2 + a], I[b + 1], I[b]}});
                };
                if (!ring.diamond)
                  for (unsigned int j = 0; j < m; ++j)
                    strip(j, j);
                else
                  {
                    for (unsigned int j = 0; j < J; ++j)
                      strip(j, j);
                    cells.push_back({{O[1 + J], O[2 + J], O[3 + J], I[J]}});
                    for (unsigned int j = J; j + 2 < m; ++j)
                      strip(j + 2, j);
                  }
              }
            outer = inner;
            xs    = inner_xs;
          }
        const unsigned int centre = add(G);
        top.on_boundary.resize(points.size(), false);
        for (unsigned int k = 0; k < 3; ++k)
          cells.push_back({{outer[k][0], outer[k][1], centre, outer[(k + 2) % 3][1]}});
        return top;
      }

      /**
       * A cell's smooth length A / E_p, E_p the 24-norm of its edges (the
       * longest edge, differentiable), and its gradient @p dl by the
       * corners' coordinates: ∂E/∂x_i = ∂E/∂e_{i-1} - ∂E/∂e_i with
       * ∂E/∂e_j = (|e_j| / E)^{p-2} e_j / E.
       */
      double
      smooth_length(const std::array<P2, 4> &x4, std::array<double, 8> &dl)
      {
        constexpr double p = 24;
        double           A = 0, e[4][2], len[4], e_max = 0;
        for (unsigned int i = 0; i < 4; ++i)
          {
            const P2 &a = x4[i], &b = x4[(i + 1) % 4];
            A += 0.5 * (a[0] * b[1] - b[0] * a[1]);
            e[i][0] = b[0] - a[0];
            e[i][1] = b[1] - a[1];
            len[i]  = std::hypot(e[i][0], e[i][1]);
            e_max   = std::max(e_max, len[i]);
          }
        double sum = 0;
        for (const double li : len)
          sum += std::pow(li / e_max, p);
        const double E = e_max * std::pow(sum, 1 / p);
        for (unsigned int i = 0; i < 4; ++i)
          {
            const P2 &         next = x4[(i + 1) % 4], &prev = x4[(i + 3) % 4];
            const unsigned int j    = (i + 3) % 4;
            const double       wj = std::pow(len[j] / E, p - 2) / E, wi = std::pow(len[i] / E, p - 2) / E;
            const double       dA[2] = {0.5 * (next[1] - prev[1]), 0.5 * (prev[0] - next[0])};
            for (unsigned int d = 0; d < 2; ++d)
              dl[2 * i + d] = dA[d] / E - A / (E * E) * (wj * e[j][d] - wi * e[i][d]);
          }
        return A / E;
      }


      /**
       * Move the interior points so that the smallest cell length (area /
       * longest edge, in units of @p h) is as large as possible: L-BFGS on
       * the smooth minimum (1/κ) ln Σ exp(-κ (l_c - 1)), with the longest
       * edge as the 24-norm of the edges, for κ = 40, 80, 160, 320 in turn.
       * The best configuration met in any evaluation with every cell convex
       * is kept.
       */
      void
      optimise_points(RingTopology &top, const double h)
      {
        auto &                    points = top.mesh.points;
        const auto &              cells  = top.mesh.cells;
        std::vector<unsigned int> variable(points.size(), dealii::numbers::invalid_unsigned_int);
        unsigned int              n_free = 0;
        for (unsigned int i = 0; i < points.size(); ++i)
          if (!top.on_boundary[i])
            variable[i] = n_free++;
        dealii::Vector<double> x(2 * n_free);
        for (unsigned int i = 0; i < points.size(); ++i)
          if (variable[i] != dealii::numbers::invalid_unsigned_int)
            for (unsigned int d = 0; d < 2; ++d)
              x[2 * variable[i] + d] = points[i][d] / h;

        const auto position = [&](const dealii::Vector<double> &z, const unsigned int i) {
          return variable[i] == dealii::numbers::invalid_unsigned_int ?
                   P2(points[i][0] / h, points[i][1] / h) :
                   P2(z[2 * variable[i]], z[2 * variable[i] + 1]);
        };
        // The smallest cell length at z, 0 if a cell is not convex.
        const auto smallest = [&](const dealii::Vector<double> &z) {
          double shortest = std::numeric_limits<double>::infinity();
          for (const auto &c : cells)
            {
              std::array<P2, 4> q;
              for (unsigned int a = 0; a < 4; ++a)
                q[a] = position(z, c[a]);
              const CellShape s = shape_of(q);
              shortest          = std::min(shortest, s.convex ? s.area / s.longest : 0.);
            }
          return shortest;
        };
        dealii::Vector<double> best          = x;
        double                 best_shortest = smallest(x);

        std::vector<double> l(cells.size());
        for (const double kappa : {40., 80., 160., 320.})
          {
            const auto objective = [&](const dealii::Vector<double> &z, dealii::Vector<double> &gradient) {
              if (const double shortest = smallest(z); shortest > best_shortest)
                {
                  best_shortest = shortest;
                  best          = z;
                }
              double                         largest = -std::numeric_limits<double>::infinity();
              std::vector<std::array<P2, 4>> q(cells.size());
              for (unsigned int c = 0; c < cells.size(); ++c)
                for (unsigned int a = 0; a < 4; ++a)
                  q[c][a] = position(z, cells[c][a]);
              // Smooth cell lengths and the soft minimum.
              std::vector<std::array<double, 8>> dl(cells.size());
              for (unsigned int c = 0; c < cells.size(); ++c)
                {
                  l[c]    = smooth_length(q[c], dl[c]);
                  largest = std::max(largest, -kappa * (l[c] - 1));
                }
              double total = 0;
              for (unsigned int c = 0; c < cells.size(); ++c)
                total += std::exp(-kappa * (l[c] - 1) - largest);
              gradient = 0;
              for (unsigned int c = 0; c < cells.size(); ++c)
                {
                  const double weight = -std::exp(-kappa * (l[c] - 1) - largest) / total;
                  for (unsigned int i = 0; i < 4; ++i)
                    if (const unsigned int v = variable[cells[c][i]]; v != dealii::numbers::invalid_unsigned_int)
                      for (unsigned int d = 0; d < 2; ++d)
                        gradient[2 * v + d] += weight * dl[c][2 * i + d];
                }
              return (largest + std::log(total)) / kappa;
            };
            dealii::SolverControl                      control(3000, 1e-10, false, false);
            dealii::SolverBFGS<dealii::Vector<double>> bfgs(control);
            dealii::Vector<double>                     z = best;
            try
              {
                bfgs.solve(objective, z);
              }
            catch (const std::exception &)
              {
                // The iteration limit or a failed line search: the best
                // configuration met so far is kept either way.
              }
          }
        for (unsigned int i = 0; i < points.size(); ++i)
          points[i] = h * position(best, i);
      }
    } // namespace


    QuadMesh2
    triangle_ring_mesh(const std::array<dealii::Point<2>, 3> &corners, const double h)
    {
      const double side = corners[0].distance(corners[1]);
      const unsigned int n = std::max(1, static_cast<int>(std::lround(side / (2 * h))));
      if (n < 4)
        throw std::invalid_argument("a ring mesh needs at least 8 cells along a side");
      // The interior's segments 1.15 h: the surface ring has h, and the
      // larger interior cells leave the points room to make the smallest
      // cell at least 0.8 h (measured, doc/running.md).
      RingTopology top = ring_topology(corners, plan_rings(2 * n, side, 1.15 * side / (2 * n)));
      optimise_points(top, side / (2 * n));
      return top.mesh;
    }


    double
    shortest_cell_length(const QuadMesh2 &mesh)
    {
      double shortest = std::numeric_limits<double>::infinity();
      for (const auto &c : mesh.cells)
        {
          std::array<P2, 4> q;
          for (unsigned int a = 0; a < 4; ++a)
            q[a] = mesh.points[c[a]];
          const CellShape s = shape_of(q);
          shortest          = std::min(shortest, s.convex ? s.area / s.longest : 0.);
        }
      return shortest;
    }
  } // namespace Geometry
} // namespace IceImpact
