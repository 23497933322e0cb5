// The FPSO collision window as a shell model (doc/running.md, "Shell
// models"): the generated window of solid shells (prm/fpso/prism_window.prm,
// 13 500 cells) written out by this test as a Gmsh shell model -- each
// member's cells projected onto its mid-plane, the member faces' grid
// lines merged into the mid-plane, the strips and crossing boxes of the
// joints dropped (they are the joints' cells) -- and read back with 'shell
// mesh'. References:
//  - the read-back mesh is the generated one, cell for cell, with the same
//    components (every T-joint, cross-joint, crossing and run-on split of
//    the window);
//  - the prism striking it for 150 steps: kinetic, internal and contact
//    energy at every row within 1e-9 of their peaks, per body and per hull
//    component, against the run on the generated window.
// Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/geometry/imported_mesh.h>
#include <ice_impact/geometry/shape.h>
#include <ice_impact/geometry/shell_model.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "prism_window.h"
#include "tests.h"
#include "time_history.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  /** The generated collision window of prm/fpso/prism_window.prm. */
  void
  generated_window(dealii::Triangulation<3> &tria, std::vector<std::string> &names)
  {
    dealii::ParameterHandler prm;
    Geometry::ShapeRegistry::declare_plugin_parameters(prm);
    prm.enter_subsection("fpso side segment");
    prm.set("Collision window", "true");
    prm.leave_subsection();
    const auto shape = Geometry::ShapeRegistry::create("fpso side segment", prm);
    shape->create_mesh(tria);
    names = shape->default_component_names();
  }

  /**
   * The shell model of an axis-aligned mesh of plates one cell thick, each
   * component's plates normal to the axis @p normal_axis[component]: every
   * pair of grid lines that are a plate's two faces becomes its mid-plane;
   * a cell becomes the quadrilateral of its member's mid-plane, unless it
   * collapses (the strip under a joint, a crossing box); boundary faces of
   * ids 1 and 3 become edges (physical curves) with their ids. Returns the
   * thickness of each component.
   */
  std::vector<double>
  write_shell_model(const dealii::Triangulation<3> &tria, const std::vector<unsigned int> &normal_axis,
                    const std::vector<std::string> &names, const std::string &file)
  {
    const auto box = [](const auto &cell) {
      std::array<std::array<double, 2>, 3> b;
      for (unsigned int d = 0; d < 3; ++d)
        b[d] = {1e300, -1e300};
      for (const unsigned int v : cell->vertex_indices())
        for (unsigned int d = 0; d < 3; ++d)
          {
            b[d][0] = std::min(b[d][0], cell->vertex(v)[d]);
            b[d][1] = std::max(b[d][1], cell->vertex(v)[d]);
          }
      return b;
    };
    // Face pairs per axis: the extents of the cells along their member's normal.
    std::array<std::map<long long, double>, 3> mid; // rounded coordinate -> mid-plane
    std::vector<double>                        thickness(names.size(), 0);
    const auto round = [](const double x) { return std::llround(x * 1e9); };
    for (const auto &cell : tria.active_cell_iterators())
      {
        const unsigned int a = normal_axis[cell->material_id()];
        const auto         b = box(cell);
        mid[a][round(b[a][0])] = mid[a][round(b[a][1])] = (b[a][0] + b[a][1]) / 2;
        thickness[cell->material_id()] = b[a][1] - b[a][0];
      }
    const auto map = [&](const unsigned int axis, const double x) {
      const auto m = mid[axis].find(round(x));
      return m == mid[axis].end() ? x : m->second;
    };
    std::map<std::array<long long, 3>, unsigned int> index;
    std::vector<dealii::Point<3>>                     nodes;
    const auto node = [&](const dealii::Point<3> &x) {
      const std::array<long long, 3> k = {round(x[0]), round(x[1]), round(x[2])};
      const auto                     i = index.emplace(k, nodes.size());
      if (i.second)
        nodes.push_back(x);
      return i.first->second + 1;
    };
    std::ostringstream quads, lines;
    unsigned int       n_quads = 0, n_lines = 0, number = 1;
    for (const auto &cell : tria.active_cell_iterators())
      {
        const unsigned int a = normal_axis[cell->material_id()], b = (a + 1) % 3, c = (a + 2) % 3;
        const auto         x = box(cell);
        const double       pa = map(a, x[a][0]), b0 = map(b, x[b][0]), b1 = map(b, x[b][1]), c0 = map(c, x[c][0]),
                     c1 = map(c, x[c][1]);
        if (b0 == b1 || c0 == c1)
          continue;
        const auto point = [&](const double pb, const double pc) {
          dealii::Point<3> p;
          p[a] = pa, p[b] = pb, p[c] = pc;
          return node(p);
        };
        // Counter-clockwise about +a.
        quads << number++ << " 3 2 " << cell->material_id() + 1 << ' ' << cell->material_id() + 1 << ' '
              << point(b0, c0) << ' ' << point(b1, c0) << ' ' << point(b1, c1) << ' ' << point(b0, c1) << '\n';
        ++n_quads;
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() && (cell->face(f)->boundary_id() == 1 || cell->face(f)->boundary_id() == 3))
            {
              const unsigned int axis = f / 2; // faces 0, 1 normal to x; 2, 3 to y; 4, 5 to z
              if (axis == a)
                continue;
              const double at = axis == b ? (f % 2 ? b1 : b0) : (f % 2 ? c1 : c0);
              const auto   end = [&](const double s) { return axis == b ? point(at, s) : point(s, at); };
              const double s0 = axis == b ? c0 : b0, s1 = axis == b ? c1 : b1;
              lines << number++ << " 1 2 " << cell->face(f)->boundary_id() << " 1 " << end(s0) << ' ' << end(s1)
                    << '\n';
              ++n_lines;
            }
      }
    std::ofstream out(file);
    out.precision(17);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n" << names.size() + 2 << '\n';
    for (unsigned int p = 0; p < names.size(); ++p)
      out << "2 " << p + 1 << " \"" << names[p] << "\"\n";
    out << "1 1 \"fixed edges\"\n1 3 \"top and bottom\"\n$EndPhysicalNames\n$Nodes\n" << nodes.size() << '\n';
    for (unsigned int k = 0; k < nodes.size(); ++k)
      out << k + 1 << ' ' << nodes[k] << '\n';
    out << "$EndNodes\n$Elements\n" << n_quads + n_lines << '\n' << quads.str() << lines.str() << "$EndElements\n";
    return thickness;
  }

  std::set<std::set<std::array<long long, 3>>>
  cells(const dealii::Triangulation<3> &tria, std::map<std::set<std::array<long long, 3>>, unsigned int> &part)
  {
    std::set<std::set<std::array<long long, 3>>> all;
    for (const auto &cell : tria.active_cell_iterators())
      {
        std::set<std::array<long long, 3>> corners;
        for (const unsigned int v : cell->vertex_indices())
          corners.insert({std::llround(cell->vertex(v)[0] * 1e9), std::llround(cell->vertex(v)[1] * 1e9),
                          std::llround(cell->vertex(v)[2] * 1e9)});
        all.insert(corners);
        part[corners] = cell->material_id();
      }
    return all;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool        root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::string file = "window." + std::to_string(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD)) + ".msh";

  dealii::Triangulation<3> generated;
  std::vector<std::string> names;
  generated_window(generated, names);
  // outer plating, inner plating: normal x; web frames: y; girders, platforms: z.
  const auto thickness = write_shell_model(generated, {0, 0, 1, 2, 2}, names, file);

  std::string thicknesses;
  for (unsigned int p = 0; p < names.size(); ++p)
    {
      std::ostringstream t;
      t.precision(17);
      t << thickness[p];
      thicknesses += (p ? ", " : "") + names[p] + ": " + t.str();
    }
  {
    auto model           = Geometry::read_gmsh_shells(file);
    model.part_thickness = thickness;
    dealii::Triangulation<3> extruded;
    model.extrude(0, 2).create_triangulation(extruded);
    std::map<std::set<std::array<long long, 3>>, unsigned int> part_a, part_b;
    const auto a = cells(generated, part_a), b = cells(extruded, part_b);
    unsigned int same_part = 0;
    for (const auto &[corners, p] : part_a)
      same_part += part_b.count(corners) && part_b[corners] == p;
    if (root)
      check(a == b && same_part == generated.n_active_cells() && model.part_names == names,
            "read back: " + std::to_string(model.shells.size()) + " shells extruded to " +
              std::to_string(extruded.n_active_cells()) + " cells, the generated window's " +
              std::to_string(generated.n_active_cells()) + " cell for cell (" + std::to_string(same_part) +
              " with the same component)");
  }

  // The prism striking both, 150 steps.
  const std::string hull_from_file = R"(
    subsection Bodies
      subsection hull
        set Shape = shell mesh
        subsection Shapes
          subsection shell mesh
            set File = )" + file + R"(
            set Thicknesses = )" + thicknesses + R"(
            set Upper face boundary id = 0
            set Lower face boundary id = 2
          end
        end
      end
    end
  )";
  const std::string short_run = R"(
    subsection Bodies
      subsection iceberg
        subsection Placement
          set Translation = -2.5985, 0, 0
        end
      end
    end
    subsection Time
      set End time = 1.5e-3
    end
    subsection Output
      set Overwrite existing output = true
      set Plots = false
      set VTU interval = 0
      set Time history interval = 10
    end
  )";
  for (const auto &[directory, extra] :
       {std::pair<std::string, std::string>{"window_generated", ""}, {"window_shell_model", hull_from_file}})
    {
      const Collision::Run run = testing::prism_window(directory, short_run + extra);
      std::ostringstream   log;
      run.execute(log, MPI_COMM_WORLD);
      MPI_Barrier(MPI_COMM_WORLD);
    }
  if (root)
    {
      const testing::TimeHistory a("window_generated/time_history.csv"), b("window_shell_model/time_history.csv");
      std::vector<std::string> columns = {"kinetic", "elastic", "plastic", "contact", "kinetic:iceberg", "kinetic:hull"};
      for (const auto &[name, k] : a.column)
        if (name.rfind("internal:hull/", 0) == 0)
          columns.push_back(name);
      double worst = 0;
      bool   ok    = a.rows.size() == b.rows.size() && a.rows.size() > 10;
      for (const std::string &c : columns)
        {
          ok = ok && b.has(c);
          if (!ok)
            break;
          double peak = 0, difference = 0;
          for (std::size_t r = 0; r < a.rows.size(); ++r)
            {
              peak       = std::max(peak, std::abs(a(a.rows[r], c)));
              difference = std::max(difference, std::abs(a(a.rows[r], c) - b(b.rows[r], c)));
            }
          worst = std::max(worst, peak > 0 ? difference / peak : difference);
        }
      check(ok && worst < 1e-9 && a(a.rows.back(), "contact_nodes:two_surface") > 0,
            "the prism on the read-back window: " + std::to_string(a.rows.size()) + " rows of " +
              std::to_string(columns.size()) +
              " energies (total, per body, per hull component) within 1e-9 of their peaks of the generated "
              "window's run (" + fmt(worst, 1) + "), in contact");
    }

  MPI_Barrier(MPI_COMM_WORLD);
  if (testing::failures() == 0)
    {
      std::filesystem::remove(file);
      if (root)
        for (const std::string d : {"window_generated", "window_shell_model"})
          std::filesystem::remove_all(d);
    }
  return testing::finish();
}
