#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/hexahedron_cells.h>
#include <ice_impact/geometry/star_shaped_mesh.h>

#include <cmath>

namespace IceImpact
{
  namespace Geometry
  {
    namespace
    {
      /**
       * Append the ni x nj x nk hexahedra with corners center + p(i+di,
       * j+dj, k+dk) (di, dj, dk in {0, 1}) to @p vertices and @p cells.
       */
      template <typename Position>
      void
      add_cells(std::vector<dealii::Point<3>> &vertices, std::vector<dealii::CellData<3>> &cells,
                const dealii::Point<3> &center, const unsigned int ni, const unsigned int nj, const unsigned int nk,
                const Position &p)
      {
        const unsigned int first = vertices.size();
        for (unsigned int k = 0; k <= nk; ++k)
          for (unsigned int j = 0; j <= nj; ++j)
            for (unsigned int i = 0; i <= ni; ++i)
              vertices.push_back(center + p(i, j, k));
        const auto id = [&](const unsigned int i, const unsigned int j, const unsigned int k) {
          return first + i + (ni + 1) * (j + (nj + 1) * k);
        };
        for (unsigned int k = 0; k < nk; ++k)
          for (unsigned int j = 0; j < nj; ++j)
            for (unsigned int i = 0; i < ni; ++i)
              {
                std::array<unsigned int, 8> ids;
                for (unsigned int c = 0; c < 8; ++c)
                  ids[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
                add_oriented_hexahedron(vertices, ids, cells);
              }
      }


      /** The mesh from its vertices and cells; boundary id 1 on the flat face of a half body, else 0. */
      void
      create_with_boundary_ids(dealii::Triangulation<3> &tria, std::vector<dealii::Point<3>> &vertices,
                               std::vector<dealii::CellData<3>> &cells, const dealii::Point<3> &center,
                               const bool half, const double L)
      {
        dealii::SubCellData       subcell;
        std::vector<unsigned int> considered;
        dealii::GridTools::delete_duplicated_vertices(vertices, cells, subcell, considered, 1e-9 * L);
        tria.create_triangulation(vertices, cells, subcell);
        for (const auto &cell : tria.active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              cell->face(f)->set_boundary_id(
                half && std::abs(cell->face(f)->center()[2] - center[2]) < 1e-9 * L ? 1 : 0);
      }
    } // namespace


    double
    count_star_shaped_elements(const double smallest_distance,
                               const double largest_distance,
                               const double h,
                               const bool   half)
    {
      // As in create_star_shaped_mesh(), in doubles.
      const double a    = 0.4 * smallest_distance;
      const double mean = 0.5 * (smallest_distance + largest_distance);
      const double n    = 2 * std::max(1., std::round(M_PI / 4 * mean / h));
      const double m    = std::max(1., std::round((largest_distance - a) / h));
      const double nz   = half ? n / 2 : n;
      return n * n * nz + (half ? 1 : 2) * n * n * m + 4 * n * nz * m;
    }


    void
    create_star_shaped_mesh(dealii::Triangulation<3> &                           tria,
                            const dealii::Point<3> &                             center,
                            const std::function<double(const dealii::Tensor<1, 3> &)> &surface_distance,
                            const double                                         smallest_distance,
                            const double                                         largest_distance,
                            const double                                         h,
                            const bool                                           half)
    {
      const double       L    = smallest_distance;
      const double       a    = 0.4 * L;
      const double       mean = 0.5 * (smallest_distance + largest_distance);
      const unsigned int n    = 2 * std::max(1, static_cast<int>(std::lround(M_PI / 4 * mean / h)));
      const unsigned int m =
        std::max(1, static_cast<int>(std::lround((largest_distance - a) / h)));

      std::vector<dealii::Point<3>>    vertices;
      std::vector<dealii::CellData<3>> cells;
      // Inner cube: z in [-a, 0] (half) or [-a, a].
      const unsigned int nz = half ? n / 2 : n;
      add_cells(vertices, cells, center, n, n, nz, [&](unsigned int i, unsigned int j, unsigned int k) {
        return dealii::Tensor<1, 3>({a * (2. * i / n - 1), a * (2. * j / n - 1), a * (1. * k / (n / 2) - 1)});
      });
      // Shells: the cube face point blended linearly to the surface point in
      // the same direction (equiangular), in layers t = k/m. 'axis' is the
      // face normal, (ua, va) run over the face; the side shells of a half
      // body (va = z) cover only v in [-1, 0].
      const auto shell = [&](const unsigned int axis, const double sign, const unsigned int ua,
                             const unsigned int va, const bool lower_half) {
        const unsigned int nv = lower_half ? n / 2 : n;
        add_cells(vertices, cells, center, n, nv, m, [&](unsigned int i, unsigned int j, unsigned int k) {
          const double         u = 2. * i / n - 1;
          const double         v = lower_half ? 1. * j / nv - 1 : 2. * j / n - 1;
          dealii::Tensor<1, 3> cube, dir;
          cube[axis] = sign * a;
          cube[ua]   = a * u;
          cube[va]   = a * v;
          dir[axis]  = sign;
          dir[ua]    = std::tan(M_PI / 4 * u);
          dir[va]    = std::tan(M_PI / 4 * v);
          dir /= dir.norm();
          const double t = 1. * k / m;
          return (1 - t) * cube + t * surface_distance(dir) * dir;
        });
      };
      shell(2, -1, 0, 1, false); // the cap around the front pole (-z)
      if (!half)
        shell(2, +1, 0, 1, false); // and around the far pole
      shell(0, -1, 1, 2, half);
      shell(0, +1, 1, 2, half);
      shell(1, -1, 0, 2, half);
      shell(1, +1, 0, 2, half);

      create_with_boundary_ids(tria, vertices, cells, center, half, L);
    }
  } // namespace Geometry
} // namespace IceImpact
