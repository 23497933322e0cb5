// The meshes of the FPSO study's shapes against their exact geometry
// (paper §3.2-3.3, Table 2; doc/validation_fpso.md):
//
// (a) prism (s = ℓ = 3 m), cube (3 m) and cone (R = 1.5 m, apex angle 90°)
//     with 0.25 m elements: volume (√3/4 s² ℓ and a³ exactly, π R² H / 3
//     up to the faceting of the conic surface, a chord sagging by at most
//     1 %), back-face area (boundary id 1: s ℓ, a², π R² up to the polygon
//     of the rim) and the striking feature's position (edge at -s√3/2,
//     face at -a, apex at -H) — all against formulas, not against the code.
// (b) the FPSO side segment with the defaults of paper Table 2: the volume
//     of each component against the member areas times thicknesses,
//     counted by hand from the documented layout (webs at (k+½) 3.5 m,
//     platforms at (k+½) 5.2 m about the collision height 13 m, girders
//     every 1.3 m of depth 0.8 m except next to a platform), the struck
//     face area L H, and the element count against the paper's 1.05·10⁵
//     (Table 2) within 25 %: ours has 8.4·10⁴, the paper's model has more
//     members than Table 2 lists (e.g. stiffeners). The collision window
//     keeps |y| <= 7, |z| <= 5.2 with every cut face fixed (boundary id 1).

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/geometry/shape.h>

#include <map>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;
using testing::relatively_close;

namespace
{
  struct Measures
  {
    std::map<unsigned int, double> volume_by_component, area_by_boundary;
    dealii::Point<3>               low{1e30, 1e30, 1e30}, high{-1e30, -1e30, -1e30};
    unsigned int                   cells = 0;
    double                         smallest_volume = 1e30;
  };

  Measures
  measure(const std::string &shape, const std::string &settings)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Shapes");
    Geometry::ShapeRegistry::declare_plugin_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Shapes\n subsection " + shape + "\n" + settings +
                                "\n end\nend\n");
    prm.enter_subsection("Shapes");
    const auto s = Geometry::ShapeRegistry::create(shape, prm);
    prm.leave_subsection();
    dealii::Triangulation<3> tria;
    s->create_mesh(tria);

    Measures m;
    for (const auto &cell : tria.active_cell_iterators())
      {
        m.volume_by_component[cell->material_id()] += cell->measure();
        m.smallest_volume = std::min(m.smallest_volume, cell->measure());
        ++m.cells;
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            m.area_by_boundary[cell->face(f)->boundary_id()] += cell->face(f)->measure();
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int d = 0; d < 3; ++d)
            {
              m.low[d]  = std::min(m.low[d], cell->vertex(v)[d]);
              m.high[d] = std::max(m.high[d], cell->vertex(v)[d]);
            }
      }
    return m;
  }

  void
  compare(const double value, const double reference, const double tolerance, const std::string &what)
  {
    check(relatively_close(value, reference, tolerance),
          what + ": " + fmt(value, 6) + " vs " + fmt(reference, 6) + " (tolerance " +
            fmt(100 * tolerance, 2) + " %)");
  }
} // namespace


int
main()
{
  const double s = 3, depth = s * std::sqrt(3.) / 2;
  {
    auto m = measure("prism", "set Element size = 0.25");
    compare(m.volume_by_component[0], std::sqrt(3.) / 4 * s * s * s, 1e-10, "prism volume");
    compare(m.area_by_boundary[1], s * s, 1e-10, "prism back face area");
    compare(-m.low[2], depth, 1e-10, "prism striking edge at z = -s√3/2");
    check(m.smallest_volume > 0, "prism cells have positive volume");
  }
  {
    auto m = measure("cube", "set Element size = 0.25");
    compare(m.volume_by_component[0], s * s * s, 1e-10, "cube volume");
    compare(m.area_by_boundary[1], s * s, 1e-10, "cube back face area");
    compare(-m.low[2], s, 1e-10, "cube striking face at z = -a");
  }
  {
    const double R = 1.5, H = R / std::tan(M_PI / 4);
    auto         m = measure("cone", "set Element size = 0.25\nset Apex angle = 90");
    compare(m.volume_by_component[0], M_PI * R * R * H / 3, 0.02, "cone volume");
    compare(m.area_by_boundary[1], M_PI * R * R, 0.01, "cone base area");
    compare(-m.low[2], H, 1e-10, "cone apex at z = -H");
    check(m.smallest_volume > 0, "cone cells have positive volume");
  }

  // (b) FPSO side segment, paper Table 2 defaults, counted by hand.
  {
    const double L = 35, H = 26, W = 3.4, to = 0.020, ti = 0.015, t = 0.014;
    const double between = (to / 2 + W - ti / 2) - to; // inner-face to outer-face gap
    const int    n_webs  = 10;                         // y = ±1.75, ..., ±15.75
    // Platforms at z - 13 = (k+½) 5.2 inside (-13, 13): ±2.6, ±7.8 (±13 are the edges).
    const int n_platforms = 4;
    // Girders at z_rel = 1.3 k within (-13, 13), except within 0.65 of a
    // platform: |z_rel| in {0, 1.3, 3.9, 5.2, 6.5, 9.1, 10.4, 11.7}, i.e.
    // k = 0, ±1, ±3, ±4, ±5, ±7, ±8, ±9 -> 15 girders.
    const int n_girders = 15;
    auto       m        = measure("fpso side segment", "");
    compare(m.volume_by_component[0], L * H * to, 1e-9, "outer plating volume L H t_o");
    compare(m.volume_by_component[1], L * H * ti, 1e-9, "inner plating volume L H t_i");
    compare(m.volume_by_component[2], n_webs * H * between * t, 1e-9,
            "web frame volume n_w H (gap) t_w");
    compare(m.volume_by_component[4], n_platforms * (L - n_webs * t) * between * t, 1e-9,
            "platform volume n_p (L - n_w t_w) (gap) t_p");
    compare(m.volume_by_component[3], n_girders * (L - n_webs * t) * 0.8 * t, 1e-9,
            "girder volume n_g (L - n_w t_w) d_g t_g");
    compare(m.area_by_boundary[2], L * H, 1e-9, "struck outer face area L H");
    compare(m.cells, 1.05e5, 0.25, "element count vs paper Table 2 (1.05e5)");
    testing::log() << "FPSO segment: " << m.cells << " elements\n";
  }
  {
    auto m = measure("fpso side segment", "set Collision window = true");
    compare(m.high[1] - m.low[1], 14, 1e-9, "window length 2 Y");
    compare(m.high[2] - m.low[2], 10.4, 1e-9, "window height 2 Z");
    compare(m.area_by_boundary[2], 14 * 10.4, 1e-9, "window struck face area");
    check(m.area_by_boundary.count(3) == 0, "window: every cut edge is fixed (no id 3)");
    testing::log() << "FPSO window: " << m.cells << " elements\n";
  }
  return testing::finish();
}
