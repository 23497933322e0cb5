// Joints of shell models extruded to solid shells (doc/running.md,
// "Shell models"): the T-beam of test solid_shell_t_joint -- a flange
// 0.3 m x 20 mm and a web 0.3 m x 14 mm, L = 2.25 m in 225 mm elements --
// written as a Gmsh shell model on the plates' mid-surfaces (flange z =
// t_f/2, web y = 0 standing on it), 2 x 10 shells each. References:
//  - the extruded mesh is the one that test builds by hand (a 14 mm strip
//    of flange cells under the web, the web's cells on the flange's top
//    face, shared nodes): the same vertices and the same cells, to 1e-12 m;
//  - the cantilever (root clamped) under its own weight (g = 100 m/s²,
//    settled by mass damping): tip deflection w L⁴ / (8 E I) + w L² /
//    (2 G A_web), w = ρ g A, within 5 % (the web must carry the shear flow
//    into the flange: unattached it would be 3 times softer);
//  - a stiffened panel, a frame crossing a stiffener (T-joints, a
//    cross-joint, their crossing in the plating, the stiffener's end inside
//    the frame): the extruded mesh is the tensor grid the generated FPSO
//    segment would build (grid lines at the members' faces, a cell steel
//    where it lies in a member), cell for cell, with the same components;
//  - a frame leaning by 45 degrees is refused naming the file.
// Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>
#include <deal.II/base/table.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/geometry/shell_model.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "tests.h"
#include "time_history.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double       L = 2.25, b_f = 0.3, t_f = 0.02, h_w = 0.3, t_w = 0.014;
  constexpr double       E = 2.1e11, nu = 0.3, rho = 7890, g = 100;
  constexpr unsigned int n = 10;

  /** The T-beam's mid-surfaces. */
  void
  write_t_beam(const std::string &file)
  {
    std::ofstream out(file);
    out.precision(17);
    // Nodes (i, k): flange k = 0, 1, 2 at y = -b/2, 0, b/2; web k = 3, 4 at
    // z = t_f + h_w/2, t_f + h_w above the joint node (i, 1).
    const auto id = [](const unsigned int i, const unsigned int k) { return 1 + k + 6 * i; };
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n2 1 \"flange\"\n2 2 \"web\"\n"
        << "$EndPhysicalNames\n$Nodes\n" << 5 * (n + 1) << '\n';
    for (unsigned int i = 0; i <= n; ++i)
      {
        const double x = i * L / n;
        out << id(i, 0) << ' ' << x << ' ' << -b_f / 2 << ' ' << t_f / 2 << '\n'
            << id(i, 1) << ' ' << x << " 0 " << t_f / 2 << '\n'
            << id(i, 2) << ' ' << x << ' ' << b_f / 2 << ' ' << t_f / 2 << '\n'
            << id(i, 3) << ' ' << x << " 0 " << t_f + h_w / 2 << '\n'
            << id(i, 4) << ' ' << x << " 0 " << t_f + h_w << '\n';
      }
    out << "$EndNodes\n$Elements\n" << 4 * n << '\n';
    unsigned int e = 1;
    for (unsigned int i = 0; i < n; ++i)
      for (const auto &[k0, k1, tag] : {std::tuple{0u, 1u, 1}, {1u, 2u, 1}, {1u, 3u, 2}, {3u, 4u, 2}})
        out << e++ << " 3 2 " << tag << ' ' << tag << ' ' << id(i, k0) << ' ' << id(i + 1, k0) << ' ' << id(i + 1, k1)
            << ' ' << id(i, k1) << '\n';
    out << "$EndElements\n";
  }

  /**
   * A stiffened panel with a frame crossing a stiffener: plating x = t_p/2
   * (y, z in [0, 1.2]), a frame y = 0.6 from the plating to x = 0.4, a
   * stiffener z = 0.6 from the plating to x = 0.2, shells of 0.2 m; with
   * @p tilted the frame leans by 45 degrees.
   */
  constexpr double t_p = 0.02, t_frame = 0.014, t_stiffener = 0.01;
  void
  write_panel(const std::string &file, const bool tilted = false)
  {
    std::ofstream out(file);
    out.precision(17);
    std::vector<dealii::Point<3>>            nodes;
    std::vector<std::array<unsigned int, 5>> quads; // 4 nodes and the part
    const auto node = [&](const dealii::Point<3> &x) {
      for (unsigned int k = 0; k < nodes.size(); ++k)
        if (nodes[k].distance(x) < 1e-12)
          return k;
      nodes.push_back(x);
      return static_cast<unsigned int>(nodes.size() - 1);
    };
    const double xs[3] = {t_p / 2, 0.2, 0.4};
    for (unsigned int j = 0; j < 6; ++j)
      for (unsigned int k = 0; k < 6; ++k)
        quads.push_back({node({t_p / 2, 0.2 * j, 0.2 * k}), node({t_p / 2, 0.2 * (j + 1), 0.2 * k}),
                         node({t_p / 2, 0.2 * (j + 1), 0.2 * (k + 1)}), node({t_p / 2, 0.2 * j, 0.2 * (k + 1)}), 1});
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int k = 0; k < 6; ++k)
        {
          const double lean = tilted ? 1 : 0; // y = 0.6 + lean (x - t_p/2)
          quads.push_back({node({xs[i], 0.6 + lean * (xs[i] - t_p / 2), 0.2 * k}),
                           node({xs[i + 1], 0.6 + lean * (xs[i + 1] - t_p / 2), 0.2 * k}),
                           node({xs[i + 1], 0.6 + lean * (xs[i + 1] - t_p / 2), 0.2 * (k + 1)}),
                           node({xs[i], 0.6 + lean * (xs[i] - t_p / 2), 0.2 * (k + 1)}), 2});
        }
    for (unsigned int j = 0; j < 6; ++j)
      quads.push_back({node({xs[0], 0.2 * j, 0.6}), node({xs[1], 0.2 * j, 0.6}), node({xs[1], 0.2 * (j + 1), 0.6}),
                       node({xs[0], 0.2 * (j + 1), 0.6}), 3});
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n3\n2 1 \"plating\"\n2 2 \"frame\"\n"
        << "2 3 \"stiffener\"\n$EndPhysicalNames\n$Nodes\n" << nodes.size() << '\n';
    for (unsigned int k = 0; k < nodes.size(); ++k)
      out << k + 1 << ' ' << nodes[k] << '\n';
    out << "$EndNodes\n$Elements\n" << quads.size() << '\n';
    for (unsigned int e = 0; e < quads.size(); ++e)
      out << e + 1 << " 3 2 " << quads[e][4] << ' ' << quads[e][4] << ' ' << quads[e][0] + 1 << ' ' << quads[e][1] + 1
          << ' ' << quads[e][2] + 1 << ' ' << quads[e][3] + 1 << '\n';
    out << "$EndElements\n";
  }

  /**
   * The same panel as the generated FPSO segment builds it: one tensor
   * grid whose lines are the members' faces, a cell steel where it lies in
   * a member (at the crossing, the frame's: the part named first).
   */
  void
  panel_reference(dealii::Triangulation<3> &tria)
  {
    const double             fw = (0.2 - t_frame / 2), sw = (0.2 - t_stiffener / 2);
    const std::vector<double> x = {t_p, 0.2 - t_p, 0.2}, y = {0.2, 0.2, fw, t_frame, fw, 0.2, 0.2},
                              z = {0.2, 0.2, sw, t_stiffener, sw, 0.2, 0.2};
    dealii::Table<3, dealii::types::material_id> id(x.size(), y.size(), z.size());
    for (unsigned int i = 0; i < x.size(); ++i)
      for (unsigned int j = 0; j < y.size(); ++j)
        for (unsigned int k = 0; k < z.size(); ++k)
          id(i, j, k) = i == 0 ? 0 : j == 3 ? 1 : (k == 3 && i == 1) ? 2 : dealii::numbers::invalid_material_id;
    dealii::GridGenerator::subdivided_hyper_rectangle(tria, {x, y, z}, dealii::Point<3>(0, 0, 0), id);
  }

  /** A cell as the sorted set of its corners, rounded to 1e-12 m. */
  std::set<std::array<long long, 3>>
  corners(const std::vector<dealii::Point<3>> &x)
  {
    std::set<std::array<long long, 3>> set;
    for (const auto &p : x)
      set.insert({std::llround(p[0] * 1e12), std::llround(p[1] * 1e12), std::llround(p[2] * 1e12)});
    return set;
  }

  std::set<std::set<std::array<long long, 3>>>
  cells(const dealii::Triangulation<3> &tria)
  {
    std::set<std::set<std::array<long long, 3>>> all;
    for (const auto &cell : tria.active_cell_iterators())
      {
        std::vector<dealii::Point<3>> x;
        for (const unsigned int v : cell->vertex_indices())
          x.push_back(cell->vertex(v));
        all.insert(corners(x));
      }
    return all;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool        root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::string dir  = "files." + std::to_string(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  std::filesystem::create_directories(dir);
  write_t_beam(dir + "/t_beam.msh");

  // The mesh of test solid_shell_t_joint, built by hand.
  dealii::Triangulation<3>  plating, web, reference;
  const std::vector<double> along(n, L / n);
  const double              side = (b_f - t_w) / 2;
  dealii::GridGenerator::subdivided_hyper_rectangle(plating, {along, {side, t_w, side}, {t_f}},
                                                    dealii::Point<3>(0, -b_f / 2, 0), dealii::Point<3>(L, b_f / 2, t_f));
  dealii::GridGenerator::subdivided_hyper_rectangle(web, {along, {t_w}, {h_w / 2, h_w / 2}},
                                                    dealii::Point<3>(0, -t_w / 2, t_f),
                                                    dealii::Point<3>(L, t_w / 2, t_f + h_w));
  dealii::GridGenerator::merge_triangulations(plating, web, reference, 1e-9);

  {
    auto model = Geometry::read_gmsh_shells(dir + "/t_beam.msh");
    model.part_thickness = {t_f, t_w};
    dealii::Triangulation<3> extruded;
    model.extrude(1, 2).create_triangulation(extruded);
    const bool same = extruded.n_vertices() == reference.n_vertices() &&
                      extruded.n_active_cells() == reference.n_active_cells() && cells(extruded) == cells(reference);
    unsigned int strip = 0;
    for (const auto &cell : extruded.active_cell_iterators())
      strip += cell->material_id() == 0 && std::abs(cell->center()[1]) < t_w;
    if (root)
      check(same && strip == n,
            "extruded T-beam = the hand-built mesh: " + std::to_string(extruded.n_active_cells()) + " cells, " +
              std::to_string(extruded.n_vertices()) + " vertices, the same corners; " + std::to_string(strip) +
              " flange cells in the strip under the web");
  }

  // The cantilever under its own weight.
  {
    const double A_f = b_f * t_f, A_w = t_w * h_w, A = A_f + A_w;
    const double z_c = (A_f * t_f / 2 + A_w * (t_f + h_w / 2)) / A;
    const double I   = b_f * t_f * t_f * t_f / 12 + A_f * std::pow(z_c - t_f / 2, 2) + t_w * h_w * h_w * h_w / 12 +
                     A_w * std::pow(t_f + h_w / 2 - z_c, 2);
    const double G = E / (2 * (1 + nu)), w = rho * g * A;
    const double theory = w * std::pow(L, 4) / (8 * E * I) + w * L * L / (2 * G * A_w);
    const double omega  = 3.516 * std::sqrt(E * I / (rho * A * std::pow(L, 4)));
    std::ostringstream text;
    text.precision(17);
    text << "set Mode = collision\nsubsection Bodies\n set Names = beam\n subsection beam\n"
         << "  set Shape = shell mesh\n  set Material model = linear elastic\n  set Element technology = solid shell\n"
         << "  subsection Shapes\n   subsection shell mesh\n    set File = " << dir << "/t_beam.msh\n"
         << "    set Thicknesses = flange: 0.02, web: 0.014\n   end\n  end\n"
         << "  subsection Material models\n   subsection linear elastic\n    set Young's modulus = 2.1e11\n"
         << "    set Poisson's ratio = 0.3\n    set Density = 7890\n   end\n  end\n"
         << "  subsection Boundary conditions\n   set Fixed nodes = plane x 0\n   set Gravity = 0, 0, " << -g
         << "\n   set Mass damping = " << 2 * omega << "\n  end\n end\nend\n"
         << "subsection Contact\n set Interfaces = none\nend\n"
         << "subsection Time\n set End time = " << 16 / omega << "\nend\n"
         << "subsection Output\n set Directory = joints_output\n set Overwrite existing output = true\n"
         << " set Plots = false\n set Time history interval = 1000000\n"
         << " set Probes = tip: beam: nearest 2.25 0 0.02\nend\n";
    dealii::ParameterHandler prm;
    declare_parameters(prm, {"beam"});
    prm.parse_input_from_string(text.str());
    Collision::Run run;
    run.parse_parameters(prm);
    std::ostringstream log;
    run.execute(log, MPI_COMM_WORLD);
    MPI_Barrier(MPI_COMM_WORLD);
    if (root)
      {
        const testing::TimeHistory history("joints_output/time_history.csv");
        const double               tip = -history(history.rows.back(), "uz:tip");
        check(testing::relatively_close(tip, theory, 0.05),
              "T-beam under its weight: tip deflection " + fmt(tip * 1e3, 4) + " mm, beam theory " +
                fmt(theory * 1e3, 4) + " mm (" + fmt(100 * (tip / theory - 1), 2) + " %, within 5 %)");
      }
  }

  // A frame crossing a stiffener: the generated segment's tensor grid.
  {
    write_panel(dir + "/panel.msh");
    auto model           = Geometry::read_gmsh_shells(dir + "/panel.msh");
    model.part_thickness = {t_p, t_frame, t_stiffener};
    dealii::Triangulation<3> extruded, reference;
    model.extrude(1, 2).create_triangulation(extruded);
    panel_reference(reference);
    std::map<unsigned int, unsigned int> count, expected;
    for (const auto &cell : extruded.active_cell_iterators())
      ++count[cell->material_id()];
    for (const auto &cell : reference.active_cell_iterators())
      ++expected[cell->material_id()];
    const bool same = extruded.n_vertices() == reference.n_vertices() &&
                      extruded.n_active_cells() == reference.n_active_cells() && cells(extruded) == cells(reference) &&
                      count == expected;
    if (root)
      check(same, "stiffened panel, frame crossing the stiffener (T-joints, a cross-joint, the crossing in the "
                  "plating, the stiffener's split run on through the frame): the extruded mesh is the tensor grid "
                  "of the generated segment: " +
                    std::to_string(extruded.n_active_cells()) + " cells (plating " + std::to_string(count[0]) +
                    ", frame " + std::to_string(count[1]) + ", stiffener " + std::to_string(count[2]) + "), " +
                    std::to_string(extruded.n_vertices()) + " vertices");
  }

  // A frame leaning by 45 degrees is refused.
  {
    write_panel(dir + "/tilted.msh", true);
    std::string message;
    try
      {
        auto model           = Geometry::read_gmsh_shells(dir + "/tilted.msh");
        model.part_thickness = {t_p, t_frame, t_stiffener};
        model.extrude(1, 2);
      }
    catch (const Geometry::MeshFileError &error)
      {
        message = error.what();
      }
    if (root)
      check(message.find("tilted.msh") != std::string::npos && message.find("angle") != std::string::npos,
            "refused, a frame at 45 degrees: " + message);
  }

  MPI_Barrier(MPI_COMM_WORLD);
  if (testing::failures() == 0)
    {
      std::filesystem::remove_all(dir);
      if (root)
        std::filesystem::remove_all("joints_output");
    }
  return testing::finish();
}
