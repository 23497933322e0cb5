// The prism's two cross-section meshes (doc/running.md, "Shapes"), built
// through the shape as a run builds them (s = ℓ = 3 m, paper §3.2), at
// element sizes h = 0.15, 0.1 and 0.05 m. Independent references:
// - volume √3/4 s² ℓ and back-face area s ℓ, exactly; the striking edge at
//   z = -s√3/2; every face on the triangle's sides cut into segments of
//   s / 2n, n = round(s / 2h), for both meshes (the faces that strike the
//   hull are meshed alike);
// - the length that sets the stable time step, l = V / largest face area
//   of each hexahedron (computed here from deal.II's cell and face measures):
//   for 'kites' the smallest is that of the cells at the centroid, whose
//   sides are the inradius s / (2√3) over n, at 120° (l = their side times
//   sin 60°, 0.5 s/2n: the closed form, to O(1/n) since the bilinear cell
//   there is a rhombus only to that order); for 'rings' the bound the
//   paper-resolution run needs, at least 0.8 h from 30 cells along a side
//   (the paper's 50 mm has 60), and 1.5 times the kites' on coarser meshes
//   (measured 0.79 h at 20 cells); every corner's Jacobian positive.

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/geometry/shape.h>

#include <cmath>
#include <iostream>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;
using testing::relatively_close;

namespace
{
  struct Measures
  {
    double       volume = 0, back_area = 0, lowest = 0, shortest = 1e30;
    double       longest_side_face = 0, shortest_side_face = 1e30;
    bool         positive_jacobians = true;
    unsigned int cells              = 0;
  };

  Measures
  measure(const std::string &mesh, const double h)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Shapes");
    Geometry::ShapeRegistry::declare_plugin_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Shapes\n subsection prism\n set Element size = " +
                                std::to_string(h) + "\n set Cross-section mesh = " + mesh + "\n end\nend\n");
    prm.enter_subsection("Shapes");
    const auto shape = Geometry::ShapeRegistry::create("prism", prm);
    prm.leave_subsection();
    dealii::Triangulation<3> tria;
    shape->create_mesh(tria);

    Measures     m;
    const double length = 3;
    for (const auto &cell : tria.active_cell_iterators())
      {
        ++m.cells;
        m.volume += cell->measure();
        double largest_face = 0;
        for (const unsigned int f : cell->face_indices())
          {
            const auto face = cell->face(f);
            largest_face    = std::max(largest_face, face->measure());
            if (!face->at_boundary())
              continue;
            const dealii::Point<3> c = face->center();
            if (face->boundary_id() == 1)
              m.back_area += face->measure();
            // A face on a sloping side (not an end face y = ±ℓ/2): its
            // extent along the side is its area over the layer thickness.
            else if (std::abs(std::abs(c[1]) - length / 2) > 1e-9)
              {
                const double layer = std::abs(face->vertex(0)[1] - face->vertex(3)[1]) +
                                     std::abs(face->vertex(0)[1] - face->vertex(1)[1]) +
                                     std::abs(face->vertex(0)[1] - face->vertex(2)[1]);
                const double along = face->measure() / (layer / 2);
                m.longest_side_face  = std::max(m.longest_side_face, along);
                m.shortest_side_face = std::min(m.shortest_side_face, along);
              }
          }
        m.shortest = std::min(m.shortest, cell->measure() / largest_face);
        for (const unsigned int v : cell->vertex_indices())
          m.lowest = std::min(m.lowest, cell->vertex(v)[2]);
        // The Jacobian at each corner: the three edges from it.
        for (unsigned int v = 0; v < 8; ++v)
          {
            const dealii::Tensor<1, 3> a = cell->vertex(v ^ 1) - cell->vertex(v);
            const dealii::Tensor<1, 3> b = cell->vertex(v ^ 2) - cell->vertex(v);
            const dealii::Tensor<1, 3> c = cell->vertex(v ^ 4) - cell->vertex(v);
            // Lexicographic corners: the sign alternates with the corner's parity.
            const int parity = ((v & 1) + ((v >> 1) & 1) + ((v >> 2) & 1)) % 2 ? -1 : 1;
            m.positive_jacobians = m.positive_jacobians && parity * (dealii::cross_product_3d(a, b) * c) > 0;
          }
      }
    return m;
  }
} // namespace


int
main()
{
  const double s = 3, depth = s * std::sqrt(3.) / 2;
  for (const double h : {0.15, 0.1, 0.05})
    {
      const unsigned int n       = std::lround(s / (2 * h));
      const double       segment = s / (2 * n);
      double             kites   = 0;
      for (const std::string mesh : {"kites", "rings"})
        {
          const Measures m    = measure(mesh, h);
          const std::string at = mesh + ", h = " + fmt(h, 3) + " (" + std::to_string(m.cells) + " cells)";
          check(relatively_close(m.volume, std::sqrt(3.) / 4 * s * s * s, 1e-12) &&
                  relatively_close(m.back_area, s * s, 1e-12) && relatively_close(-m.lowest, depth, 1e-12),
                at + ": volume √3/4 s² ℓ, back face s ℓ, striking edge at -s√3/2");
          check(relatively_close(m.shortest_side_face, segment, 1e-9) &&
                  relatively_close(m.longest_side_face, segment, 1e-9),
                at + ": the sloping faces cut into s / 2n = " + fmt(segment * 1e3, 4) + " mm");
          check(m.positive_jacobians, at + ": every corner's Jacobian positive");
          if (mesh == "kites")
            {
              kites = m.shortest;
              check(m.shortest >= 0.5 * segment && m.shortest <= 0.5 * segment * (1 + 1. / n),
                    at + ": shortest V / largest face " + fmt(m.shortest / h, 2) +
                      " h, the centroid cells' 0.5 s / 2n to O(1/n)");
            }
          else
            {
              // The optimised points' figure goes to the log, not into the
              // compared output: its third digit may move with the libm.
              std::cout << at << ": shortest V / largest face " << m.shortest / h << " h\n";
              if (n >= 15)
                check(m.shortest >= 0.8 * h, at + ": shortest V / largest face at least 0.8 h (30 or more "
                                                  "cells along a side)");
              else
                check(m.shortest >= 1.5 * kites,
                      at + ": shortest V / largest face at least 1.5 times the kites' (fewer than 30 cells "
                           "along a side)");
            }
        }
    }
  return testing::finish();
}
