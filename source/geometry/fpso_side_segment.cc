#include <deal.II/base/table.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/geometry/shape.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * The FPSO double-side hull segment of paper Table 2 and Fig. 6, built
     * from plates of one hexahedron through the thickness (for the solid-
     * shell element) that share nodes where they meet (welded joints).
     *
     * Frame: the collision point is the origin, on the outer face of the
     * outer plating (x = 0), mid-way between two transverse web frames
     * (paper §3.2) and between two platforms; x points inboard (the iceberg
     * comes from x < 0 moving in +x), y along the ship, z up. Members:
     *  - outer plating x ∈ [0, t_o] and inner plating about the plane
     *    x = t_o/2 + W (W the side width between the mid-planes);
     *  - transverse web frames, planes y = (k + ½) s_w, between the shells;
     *  - platforms (side stringers), planes z = (k + ½) s_p, between the
     *    shells;
     *  - longitudinal girders, planes z = k s_g, from the outer plating
     *    inboard over the girder depth, except where a platform lies within
     *    one girder spacing' half.
     * The segment spans y ∈ [-L/2, L/2] and z ∈ [-z_c, H - z_c]; with
     * 'Collision window' only |y| ≤ Y and |z| ≤ Z are kept.
     *
     * Mesh: one tensor-product grid whose lines are the members' faces plus
     * in-plane subdivisions of about the element size; a grid cell is steel
     * if it lies in a member (GridGenerator::subdivided_hyper_rectangle with
     * holes). So every joint is conforming, and the plating under a web,
     * platform or girder has a strip of cells as wide as that member's
     * thickness. Material ids = components, in order: outer plating, inner
     * plating, transverse web frame, longitudinal girder, platform; a cell
     * in two members belongs to the first of the shells, web, platform,
     * girder. Boundary ids: 0 free, 1 the fixed ends y = ±L/2 and the cut
     * edges of a window, 2 the outer face of the outer plating (the struck
     * surface), 3 the top and bottom edges z = -z_c, H - z_c.
     */
    class FpsoSideSegment : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        using dealii::Patterns::Bool;
        using dealii::Patterns::Double;
        prm.declare_entry("Length", "35", Double(), "Segment length L along the ship (y) [m] (paper Table 2: 35 m).");
        prm.declare_entry("Side height", "26", Double(), "Height H of the side (z) [m] (paper Table 2: 26 m).");
        prm.declare_entry("Side width", "3.4", Double(),
                          "Distance W between the mid-planes of the outer and inner plating [m] "
                          "(paper Table 2, side shell spacing: 3.4 m).");
        prm.declare_entry("Outer plating thickness", "0.020", Double(), "t_o [m] (paper Table 2: 20 mm).");
        prm.declare_entry("Inner plating thickness", "0.015", Double(), "t_i [m] (paper Table 2: 15 mm).");
        prm.declare_entry("Web frame thickness", "0.014", Double(),
                          "Transverse web frames [m] (paper Table 2: 14 mm, as the stringers).");
        prm.declare_entry("Platform thickness", "0.014", Double(),
                          "Platforms / side stringers [m] (paper Table 2: 14 mm).");
        prm.declare_entry("Girder thickness", "0.014", Double(),
                          "Longitudinal girders [m] (14 mm, as the other internal members).");
        prm.declare_entry("Web frame spacing", "3.5", Double(),
                          "s_w [m]; webs at y = (k + ½) s_w, so the collision point is mid-way "
                          "between two (paper §3.2). The paper gives no value; 3.5 m divides the "
                          "35 m segment into 10 bays, a usual FPSO frame spacing.");
        prm.declare_entry("Platform spacing", "5.2", Double(),
                          "s_p [m]; platforms at z = (k + ½) s_p about the collision height. "
                          "The paper gives no value; 5.2 m divides the 26 m side into five bays (four platforms).");
        prm.declare_entry("Girder spacing", "1.3", Double(),
                          "s_g [m]; longitudinal girders at z = k s_g, one at the collision height "
                          "(paper §3.2: girder and outer plating carry the first load). Our "
                          "choice; 0 = no girders.");
        prm.declare_entry("Girder depth", "0.8", Double(),
                          "Inboard extent of a girder from the outer plating [m]; our choice.");
        prm.declare_entry("Collision height", "13", Double(),
                          "Height of the collision point above the bottom edge of the side [m].");
        prm.declare_entry("Element size", "0.225", Double(),
                          "Target in-plane element size [m] (paper Table 2: 225 mm); plates "
                          "have one element through the thickness.");
        prm.declare_entry("Collision window", "false", Bool(),
                          "Keep only |y| <= 'Window half length' and |z| <= 'Window half "
                          "height' about the collision point, its cut edges fixed (boundary "
                          "id 1): a fast model of the struck region.");
        prm.declare_entry("Window half length", "7", Double(),
                          "Y [m]; the default 2 s_w keeps the four nearest web frames.");
        prm.declare_entry("Window half height", "5.2", Double(),
                          "Z [m]; the default s_p keeps the two nearest platforms.");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        length           = positive(prm, "Length");
        height           = positive(prm, "Side height");
        width            = positive(prm, "Side width");
        t_outer          = positive(prm, "Outer plating thickness");
        t_inner          = positive(prm, "Inner plating thickness");
        t_web            = positive(prm, "Web frame thickness");
        t_platform       = positive(prm, "Platform thickness");
        t_girder         = positive(prm, "Girder thickness");
        web_spacing      = positive(prm, "Web frame spacing");
        platform_spacing = positive(prm, "Platform spacing");
        girder_spacing   = get_number(prm, "Girder spacing");
        girder_depth     = get_number(prm, "Girder depth");
        collision_height = get_number(prm, "Collision height");
        h                = positive(prm, "Element size");
        window           = prm.get_bool("Collision window");
        window_y         = positive(prm, "Window half length");
        window_z         = positive(prm, "Window half height");

        require(t_outer / 2 + t_inner / 2 < width, "Side width",
                "must exceed half the outer plus half the inner plating thickness");
        require(web_spacing > t_web, "Web frame spacing", "must exceed the web frame thickness");
        require(web_spacing / 2 + t_web / 2 < length / 2, "Web frame spacing",
                "leaves no web frame in the segment: the nearest lie at y = ±s_w/2, beyond "
                "the ends ±Length/2");
        require(platform_spacing > t_platform, "Platform spacing", "must exceed the platform thickness");
        require(girder_spacing >= 0, "Girder spacing", "must not be negative (0 = no girders)");
        require(girder_spacing == 0 || girder_spacing > t_girder, "Girder spacing",
                "must exceed the girder thickness");
        require(girder_spacing == 0 || (girder_depth > 0 && t_outer + girder_depth < inner_face()),
                "Girder depth", "must be positive and end before the inner plating");
        require(collision_height > 0 && collision_height < height, "Collision height",
                "must lie inside the side (0 < z_c < Side height)");
        require(h < std::min({length, height, width}), "Element size",
                "must be smaller than the segment");
        if (window)
          {
            require(window_y < length / 2, "Window half length", "must be less than half the Length");
            require(window_z < std::min(collision_height, height - collision_height), "Window half height",
                    "must keep the window inside the side");
          }
      }

      /**
       * The plates' areas over h², one element through the thickness: a
       * bound for the mesh within the strips under the joints (test
       * shapes_geometry: the exact count is 8.4·10⁴ for the defaults).
       */
      ElementEstimate
      estimate_elements() const override
      {
        const double y = window ? 2 * window_y : length;
        const double z = window ? 2 * window_z : height;
        const double n_webs      = std::floor(y / web_spacing) + 1;
        const double n_platforms = std::floor(z / platform_spacing) + 1;
        const double n_girders   = girder_spacing > 0 ? std::floor(z / girder_spacing) + 1 : 0;
        const double area = 2 * y * z + n_webs * z * width + n_platforms * y * width +
                            n_girders * y * girder_depth;
        return {area / (h * h), "Element size"};
      }

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        const double y0 = window ? -window_y : -length / 2, y1 = -y0;
        const double z0 = window ? -window_z : -collision_height;
        const double z1 = window ? window_z : height - collision_height;

        const auto webs      = member_planes(web_spacing, 0.5, y0, y1, t_web);
        const auto platforms = member_planes(platform_spacing, 0.5, z0, z1, t_platform);
        std::vector<double> girders;
        if (girder_spacing > 0)
          for (const double z : member_planes(girder_spacing, 0, z0, z1, t_girder))
            if (std::none_of(platforms.begin(), platforms.end(),
                             [&](const double p) { return std::abs(p - z) < girder_spacing / 2; }))
              girders.push_back(z);

        // Grid lines: the members' faces, then subdivision of every interval.
        std::vector<double> xs = {0, t_outer, inner_face(), inner_face() + t_inner};
        if (!girders.empty())
          xs.push_back(t_outer + girder_depth);
        std::vector<double> ys = {y0, y1}, zs = {z0, z1};
        for (const double y : webs)
          ys.insert(ys.end(), {y - t_web / 2, y + t_web / 2});
        for (const double z : platforms)
          zs.insert(zs.end(), {z - t_platform / 2, z + t_platform / 2});
        for (const double z : girders)
          zs.insert(zs.end(), {z - t_girder / 2, z + t_girder / 2});
        const std::vector<std::vector<double>> steps = {subdivide(xs), subdivide(ys), subdivide(zs)};

        dealii::GridGenerator::subdivided_hyper_rectangle(tria, steps, dealii::Point<3>(0, y0, z0),
                                                          material_ids(steps, y0, z0, webs, platforms, girders));
        set_boundary_ids(tria, y0, y1, z0, z1);
      }

      /** Material id of each cell of the grid of @p steps by its centre, or a hole. */
      dealii::Table<3, dealii::types::material_id>
      material_ids(const std::vector<std::vector<double>> &steps, const double y0, const double z0,
                   const std::vector<double> &webs, const std::vector<double> &platforms,
                   const std::vector<double> &girders) const
      {
        const std::array<std::size_t, 3> n = {{steps[0].size(), steps[1].size(), steps[2].size()}};
        dealii::Table<3, dealii::types::material_id> ids(n[0], n[1], n[2]);
        const auto within = [](const double c, const std::vector<double> &planes, const double t) {
          return std::any_of(planes.begin(), planes.end(),
                             [&](const double p) { return std::abs(c - p) < t / 2; });
        };
        double xc = steps[0][0] / 2;
        for (unsigned int i = 0; i < n[0]; ++i)
          {
            double yc = y0 + steps[1][0] / 2;
            for (unsigned int j = 0; j < n[1]; ++j)
              {
                double zc = z0 + steps[2][0] / 2;
                for (unsigned int k = 0; k < n[2]; ++k)
                  {
                    dealii::types::material_id id = dealii::numbers::invalid_material_id;
                    const bool between = xc > t_outer && xc < inner_face();
                    if (xc < t_outer)
                      id = outer_plating;
                    else if (xc > inner_face())
                      id = inner_plating;
                    else if (between && within(yc, webs, t_web))
                      id = web_frame;
                    else if (between && within(zc, platforms, t_platform))
                      id = platform;
                    else if (xc < t_outer + girder_depth && within(zc, girders, t_girder))
                      id = girder;
                    ids(i, j, k) = id;
                    if (k + 1 < n[2])
                      zc += (steps[2][k] + steps[2][k + 1]) / 2;
                  }
                if (j + 1 < n[1])
                  yc += (steps[1][j] + steps[1][j + 1]) / 2;
              }
            if (i + 1 < n[0])
              xc += (steps[0][i] + steps[0][i + 1]) / 2;
          }
        return ids;
      }

      /** The boundary ids of the class documentation, from the faces' centres. */
      void
      set_boundary_ids(dealii::Triangulation<3> &tria, const double y0, const double y1, const double z0,
                       const double z1) const
      {
        const double tol = 1e-6 * h;
        for (const auto &cell : tria.active_cell_iterators())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                const dealii::Point<3> c  = cell->face(f)->center();
                dealii::types::boundary_id b = 0;
                if (std::abs(c[1] - y0) < tol || std::abs(c[1] - y1) < tol)
                  b = 1;
                else if (std::abs(c[2] - z0) < tol || std::abs(c[2] - z1) < tol)
                  b = window ? 1 : 3;
                else if (std::abs(c[0]) < tol)
                  b = 2;
                cell->face(f)->set_boundary_id(b);
              }
      }

      std::vector<std::string>
      default_component_names() const override
      {
        return {"outer plating", "inner plating", "transverse web frame", "longitudinal girder",
                "platform"};
      }

    private:
      enum Component : dealii::types::material_id
      {
        outer_plating = 0,
        inner_plating,
        web_frame,
        girder,
        platform
      };

      static double
      positive(dealii::ParameterHandler &prm, const std::string &entry)
      {
        const double value = get_number(prm, entry);
        require(value > 0, entry, "must be positive");
        return value;
      }

      /** x of the outboard face of the inner plating. */
      double
      inner_face() const
      {
        return t_outer / 2 + width - t_inner / 2;
      }

      /** Planes (k + offset) s inside [low, high] with room for a member of thickness t. */
      static std::vector<double>
      member_planes(const double s, const double offset, const double low, const double high,
                    const double t)
      {
        std::vector<double> planes;
        for (long k = static_cast<long>(std::floor(low / s)) - 1; (k + offset) * s <= high; ++k)
          {
            const double p = (k + offset) * s;
            if (p - t / 2 > low && p + t / 2 < high)
              planes.push_back(p);
          }
        return planes;
      }

      /** Step sizes between the sorted @p lines, each interval cut into ~h steps. */
      std::vector<double>
      subdivide(std::vector<double> lines) const
      {
        std::sort(lines.begin(), lines.end());
        lines.erase(std::unique(lines.begin(), lines.end(),
                                [&](const double a, const double b) { return b - a < 1e-9; }),
                    lines.end());
        std::vector<double> steps;
        for (unsigned int i = 0; i + 1 < lines.size(); ++i)
          {
            const double       gap = lines[i + 1] - lines[i];
            const unsigned int m   = std::max(1, static_cast<int>(std::lround(gap / h)));
            steps.insert(steps.end(), m, gap / m);
          }
        return steps;
      }

      double length = 35, height = 26, width = 3.4;
      double t_outer = 0.020, t_inner = 0.015, t_web = 0.014, t_platform = 0.014, t_girder = 0.014;
      double web_spacing = 3.5, platform_spacing = 5.2, girder_spacing = 1.3, girder_depth = 0.8;
      double collision_height = 13;
      double h                = 0.225;
      bool   window           = false;
      double window_y = 7, window_z = 5.2;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::FpsoSideSegment,
                          "fpso side segment",
                          "FPSO double-side hull segment of paper Table 2: outer and inner "
                          "plating, transverse web frames, longitudinal girders, platforms; "
                          "collision point at the origin, x inboard; boundary ids 0 = free, "
                          "1 = fixed ends and cut edges, 2 = struck outer face, 3 = top/bottom "
                          "edges")
