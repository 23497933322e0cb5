#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/shape.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * The spherical iceberg of paper §3.1: a sphere of given radius
     * truncated by a flat back face through its centre (a hemisphere), the
     * pole pointing in -z; or, with 'Portion = full sphere', the whole
     * sphere (to be held at its far pole instead of its back face). Meshed like a "cubed sphere": an inner cube of
     * half-width 0.4 R and shells that join each cube face to the matching
     * cap of the sphere (equiangular grid), so that no cell has more than one
     * face on the sphere and none is degenerate. The grid has n = round(π R /
     * 2h) (even) cells along a cube edge, giving surface cells of about the
     * element size h, and round(0.6 R / h) radial layers. The plane z = 0 is
     * a grid plane, so the back face is exactly flat.
     * Boundary ids: 0 the spherical surface, 1 the flat back face (held).
     */
    class Sphere : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Radius", "1", dealii::Patterns::Double(),
                          "Sphere radius R [m] (paper §3.1: 1 m).");
        prm.declare_entry("Element size", "0.05", dealii::Patterns::Double(),
                          "Target edge length of the surface elements [m] (paper §3.1: "
                          "50 mm, after the convergence study of Gao et al. 2015); the "
                          "inner core is meshed about twice as finely.");
        prm.declare_entry("Center", "0, 0, 0",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Centre of the sphere = centre of the flat back face [m]; "
                          "the pole is at center - (0, 0, R).");
        prm.declare_entry("Portion", "hemisphere", dealii::Patterns::Selection("hemisphere|full sphere"),
                          "'hemisphere': the paper's body, truncated by a flat back face "
                          "(boundary id 1) through the centre; 'full sphere': the whole "
                          "sphere, all of its surface id 0 (hold it e.g. at its far pole).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        radius = get_number(prm, "Radius");
        h      = get_number(prm, "Element size");
        require(radius > 0, "Radius", "must be positive");
        require(h > 0, "Element size", "must be positive");
        require(h <= radius, "Element size", "must not exceed the radius");
        const auto c = parse_number_list(prm.get("Center"), "Center");
        center       = dealii::Point<3>(c[0], c[1], c[2]);
        full         = prm.get("Portion") == "full sphere";
      }

      ElementEstimate
      estimate_elements() const override
      {
        // The inner cube n x n x nz, one shell of n x n x m per pole cap and
        // four side shells of n x nz x m (see create_mesh()).
        const double n  = cube_edge_elements();
        const double m  = radial_layers();
        const double nz = full ? n : n / 2;
        return {n * n * nz + (full ? 2 : 1) * n * n * m + 4 * n * nz * m, "Element size"};
      }

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        const double       a = inner_cube;
        const unsigned int n = static_cast<unsigned int>(cube_edge_elements());
        const unsigned int m = static_cast<unsigned int>(radial_layers());

        std::vector<dealii::Point<3>>    vertices;
        std::vector<dealii::CellData<3>> cells;
        // Add the hexahedron with corners p(i+di, j+dj, k+dk), correctly
        // oriented (positive Jacobian).
        const auto add_cells = [&](const unsigned int ni, const unsigned int nj,
                                   const unsigned int nk, const auto &p) {
          const unsigned int first = vertices.size();
          for (unsigned int k = 0; k <= nk; ++k)
            for (unsigned int j = 0; j <= nj; ++j)
              for (unsigned int i = 0; i <= ni; ++i)
                vertices.push_back(center + radius * p(i, j, k));
          const auto id = [&](const unsigned int i, const unsigned int j, const unsigned int k) {
            return first + i + (ni + 1) * (j + (nj + 1) * k);
          };
          for (unsigned int k = 0; k < nk; ++k)
            for (unsigned int j = 0; j < nj; ++j)
              for (unsigned int i = 0; i < ni; ++i)
                {
                  dealii::CellData<3> cell;
                  for (unsigned int c = 0; c < 8; ++c)
                    cell.vertices[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
                  const dealii::Tensor<1, 3> ex = vertices[cell.vertices[1]] - vertices[cell.vertices[0]];
                  const dealii::Tensor<1, 3> ey = vertices[cell.vertices[2]] - vertices[cell.vertices[0]];
                  const dealii::Tensor<1, 3> ez = vertices[cell.vertices[4]] - vertices[cell.vertices[0]];
                  if (dealii::cross_product_3d(ex, ey) * ez < 0)
                    for (unsigned int c = 0; c < 8; c += 2)
                      std::swap(cell.vertices[c], cell.vertices[c + 1]);
                  cells.push_back(cell);
                }
        };

        // Inner cube: z in [-a, 0] (hemisphere) or [-a, a].
        const unsigned int nz = full ? n : n / 2;
        add_cells(n, n, nz, [&](unsigned int i, unsigned int j, unsigned int k) {
          return dealii::Point<3>(a * (2. * i / n - 1), a * (2. * j / n - 1), a * (1. * k / (n / 2) - 1));
        });
        // Shells: the cube face point blended linearly to the sphere point in
        // the same direction (equiangular on the sphere), in layers t = k/m.
        // 'axis' is the face normal, (ua, va) run over the face; side shells
        // (va = z) cover only v in [-1, 0].
        const auto shell = [&](const unsigned int axis, const double sign, const unsigned int ua,
                               const unsigned int va, const bool lower_half) {
          const unsigned int nv = lower_half ? n / 2 : n;
          add_cells(n, nv, m, [&](unsigned int i, unsigned int j, unsigned int k) {
            const double     u = 2. * i / n - 1;
            const double     v = lower_half ? 1. * j / nv - 1 : 2. * j / n - 1;
            dealii::Point<3> cube, dir;
            cube[axis] = sign * a;
            cube[ua]   = a * u;
            cube[va]   = a * v;
            dir[axis]  = sign;
            dir[ua]    = std::tan(M_PI / 4 * u);
            dir[va]    = std::tan(M_PI / 4 * v);
            const double t = 1. * k / m;
            return dealii::Point<3>((1 - t) * cube + t * (dir / dir.norm()));
          });
        };
        shell(2, -1, 0, 1, false); // the cap around the pole
        if (full)
          shell(2, +1, 0, 1, false); // and around the far pole
        shell(0, -1, 1, 2, !full);
        shell(0, +1, 1, 2, !full);
        shell(1, -1, 0, 2, !full);
        shell(1, +1, 0, 2, !full);

        dealii::SubCellData subcell;
        std::vector<unsigned int> considered;
        dealii::GridTools::delete_duplicated_vertices(vertices, cells, subcell, considered,
                                                      1e-9 * radius);
        tria.create_triangulation(vertices, cells, subcell);
        for (const auto &cell : tria.active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              cell->face(f)->set_boundary_id(
                !full && std::abs(cell->face(f)->center()[2] - center[2]) < 1e-9 * radius ? 1 : 0);
      }

      std::set<dealii::types::boundary_id>
      default_held_boundary_ids() const override
      {
        if (full)
          return {};
        return {1};
      }

    private:
      /** Half-width of the inner cube relative to the radius. */
      static constexpr double inner_cube = 0.4;

      /** n, even (doubles: the estimate may be huge). */
      double
      cube_edge_elements() const
      {
        return 2 * std::max(1., std::round(M_PI / 4 * radius / h));
      }

      /** m, the layers between the cube and the sphere. */
      double
      radial_layers() const
      {
        return std::max(1., std::round((1 - inner_cube) * radius / h));
      }

      double           radius = 1;
      double           h      = 0.05;
      dealii::Point<3> center;
      bool             full = false;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::Sphere,
                          "sphere",
                          "hemisphere (sphere truncated by a flat back face through its "
                          "centre, pole towards -z) or full sphere; boundary ids 0 = "
                          "surface, 1 = back face")
