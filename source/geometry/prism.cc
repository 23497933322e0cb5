#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/hexahedron_cells.h>
#include <ice_impact/geometry/shape.h>
#include <ice_impact/geometry/triangle_quad_mesh.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * The prismatic iceberg of paper §3.2 (Fig. 6): a prism whose cross-
     * section is an equilateral triangle of side s (3 m) and whose length
     * is ℓ (the paper's "height", 3 m), striking with an edge. The triangle
     * lies in the x-z plane with one side on the back face z = z_c
     * (boundary id 1, held and driven) and the opposite vertex, the
     * striking edge along y, at z = z_c - s √3/2; the prism spans
     * y in [-ℓ/2, ℓ/2] about the centre.
     *
     * Mesh ('Cross-section mesh'): 2n segments of s / 2n along each side
     * of the triangle (n = round(s / 2h)), extruded in round(ℓ / h) layers,
     * so that the striking edge is a mesh line. 'kites': the triangle split
     * into three quadrilaterals by its centroid and the midpoints of its
     * sides, each meshed with n x n bilinear cells, √3 times smaller at the
     * centroid than at the corners; 'rings': triangle_ring_mesh(), no cell
     * shorter than about 0.8 h. Boundary ids: 0 the exposed faces, 1 the
     * back face.
     */
    class Prism : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Side length", "3", dealii::Patterns::Double(),
                          "Side s of the triangular cross-section [m] (paper §3.2: 3 m).");
        prm.declare_entry("Length", "3", dealii::Patterns::Double(),
                          "Length ℓ of the prism along its striking edge [m] (the paper's "
                          "'height', 3 m).");
        prm.declare_entry("Element size", "0.05", dealii::Patterns::Double(),
                          "Target edge length of the hexahedra [m].");
        prm.declare_entry("Cross-section mesh", "kites", dealii::Patterns::Selection("kites|rings"),
                          "Mesh of the triangle: 'kites' (three quadrilaterals from the centroid, "
                          "cells down to 0.58 h next to it, which set the stable step) or 'rings' "
                          "(rings parallel to the sides, no cell shorter than about 0.8 h: a step "
                          "1.6 times larger, fewer cells; needs h <= s / 7). doc/running.md, "
                          "\"Shapes\".");
        prm.declare_entry("Center", "0, 0, 0",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Centre of the back face [m]; the striking edge runs along y "
                          "at center - (0, 0, s √3/2).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        side   = get_number(prm, "Side length");
        length = get_number(prm, "Length");
        h      = get_number(prm, "Element size");
        require(side > 0, "Side length", "must be positive");
        require(length > 0, "Length", "must be positive");
        require(h > 0 && h <= std::min(side / 2, length), "Element size",
                "must be positive and not exceed half the side length or the length");
        rings = prm.get("Cross-section mesh") == "rings";
        require(!rings || std::lround(side / (2 * h)) >= 4, "Element size",
                "must be at most a seventh of the side length for 'Cross-section mesh = rings' (at "
                "least 8 cells along a side)");
        const auto c = parse_number_list(prm.get("Center"), "Center");
        center       = dealii::Point<3>(c[0], c[1], c[2]);
      }

      /** The kites' count; the rings have fewer cells. */
      ElementEstimate
      estimate_elements() const override
      {
        const double n = std::max(1., std::round(side / (2 * h)));
        return {3 * n * n * std::max(1., std::round(length / h)), "Element size"};
      }

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        std::vector<dealii::Point<3>>    vertices;
        std::vector<dealii::CellData<3>> cells;
        if (rings)
          ring_cells(vertices, cells);
        else
          kite_cells(vertices, cells);
        dealii::SubCellData       subcell;
        std::vector<unsigned int> considered;
        dealii::GridTools::delete_duplicated_vertices(vertices, cells, subcell, considered, 1e-9 * side);
        tria.create_triangulation(vertices, cells, subcell);
        for (const auto &cell : tria.active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              cell->face(f)->set_boundary_id(
                std::abs(cell->face(f)->center()[2] - center[2]) < 1e-9 * side ? 1 : 0);
      }

      std::set<dealii::types::boundary_id>
      default_held_boundary_ids() const override
      {
        return {1};
      }

    private:
      /** Layers along the striking edge. */
      unsigned int
      n_layers() const
      {
        return std::max(1, static_cast<int>(std::lround(length / h)));
      }

      /** The ring cross-section (corners A, C, B counterclockwise in x-z), extruded. */
      void
      ring_cells(std::vector<dealii::Point<3>> &vertices, std::vector<dealii::CellData<3>> &cells) const
      {
        const double    depth   = side * std::sqrt(3.) / 2;
        const QuadMesh2 section = triangle_ring_mesh(
          {{dealii::Point<2>(-side / 2, 0.), dealii::Point<2>(0., -depth), dealii::Point<2>(side / 2, 0.)}}, h);
        const unsigned int ny = n_layers(), np = section.points.size();
        for (unsigned int k = 0; k <= ny; ++k)
          for (const auto &p : section.points)
            vertices.push_back(center + dealii::Point<3>(p[0], length * (1. * k / ny - 0.5), p[1]));
        for (unsigned int k = 0; k < ny; ++k)
          for (const auto &q : section.cells)
            {
              // deal.II's lexicographic order: the quadrilateral's corners
              // 0, 1, 3, 2 in layer k, then in layer k + 1.
              std::array<unsigned int, 8> ids;
              for (unsigned int layer = 0; layer < 2; ++layer)
                for (unsigned int c = 0; c < 4; ++c)
                  ids[4 * layer + c] = (k + layer) * np + q[c < 2 ? c : 5 - c];
              add_oriented_hexahedron(vertices, ids, cells);
            }
      }

      /** The three bilinear quadrilaterals, extruded. */
      void
      kite_cells(std::vector<dealii::Point<3>> &vertices, std::vector<dealii::CellData<3>> &cells) const
      {
        struct P2 // a point (x, z) of the cross-section
        {
          double x, z;
        };
        const double depth   = side * std::sqrt(3.) / 2;
        const P2     A       = {-side / 2, 0}, B = {side / 2, 0}, C = {0, -depth};
        const auto   mid     = [](const P2 &p, const P2 &q) { return P2{(p.x + q.x) / 2, (p.z + q.z) / 2}; };
        const P2     G       = {0, -depth / 3};
        const unsigned int n  = std::max(1, static_cast<int>(std::lround(side / (2 * h))));
        const unsigned int ny = n_layers();
        // Each quadrilateral: a triangle vertex, the midpoints of its two
        // sides and the centroid, as corners (0,0), (1,0), (1,1), (0,1).
        const std::array<std::array<P2, 4>, 3> quads{{{{A, mid(A, B), G, mid(C, A)}},
                                                      {{B, mid(B, C), G, mid(A, B)}},
                                                      {{C, mid(C, A), G, mid(B, C)}}}};
        for (const auto &q : quads)
          {
            const unsigned int first = vertices.size();
            for (unsigned int k = 0; k <= ny; ++k)
              for (unsigned int j = 0; j <= n; ++j)
                for (unsigned int i = 0; i <= n; ++i)
                  {
                    const double u = 1. * i / n, v = 1. * j / n;
                    const double w[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v};
                    double       x = 0, z = 0;
                    for (unsigned int c = 0; c < 4; ++c)
                      {
                        x += w[c] * q[c].x;
                        z += w[c] * q[c].z;
                      }
                    vertices.push_back(center + dealii::Point<3>(x, length * (1. * k / ny - 0.5), z));
                  }
            const auto id = [&](const unsigned int i, const unsigned int j, const unsigned int k) {
              return first + i + (n + 1) * (j + (n + 1) * k);
            };
            for (unsigned int k = 0; k < ny; ++k)
              for (unsigned int j = 0; j < n; ++j)
                for (unsigned int i = 0; i < n; ++i)
                  {
                    std::array<unsigned int, 8> ids;
                    for (unsigned int c = 0; c < 8; ++c)
                      ids[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
                    add_oriented_hexahedron(vertices, ids, cells);
                  }
          }
      }

      double           side   = 3;
      double           length = 3;
      double           h      = 0.05;
      bool             rings  = false;
      dealii::Point<3> center;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::Prism,
                          "prism",
                          "triangular prism striking edge-first (edge along y, towards -z), "
                          "back face at the centre; boundary ids 0 = exposed faces, 1 = back face")
