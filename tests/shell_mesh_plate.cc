// Shell models extruded to solid shells (doc/running.md, "Shell models"):
// the quarter of a clamped square plate, a = 3.4 m, t = 20 mm, 8 x 8
// shells, elastic hull steel, under a pressure ramped to q = 500 Pa and
// settled by mass damping, written by this test as a Gmsh shell model
// (mid-surface z = t/2, thickness from 'Thicknesses', the clamped edges a
// physical curve) and as an Abaqus deck (nodes on the lower face z = 0,
// *SHELL SECTION OFFSET=SNEG, the clamped edges a *NSET). References:
//  - the same run on the generated block of 8 x 8 x 1 cells with
//    'Element technology = solid shell': centre deflection and energies
//    within 1e-9 for both files (the same mesh);
//  - Timoshenko & Woinowsky-Krieger, Table 35: w_max = 0.00126 q a^4 / D
//    within 5 %;
//  - an L-shaped plate folded by 90 degrees: the extruded volume is the
//    mid-surface area times t exactly (the fold's nodes move by
//    t / (2 cos 45°) along the mean normal);
//  - a web standing on half the plate (its joint line ends inside the
//    plate): the volume of plate and web, the joint counted once;
//  - refusals naming the entry and the file: a part without thickness, a
//    thickness for a part the file lacks, a triangle.
// Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/geometry/shell_model.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests.h"
#include "time_history.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double       a = 3.4, t = 0.02, q = 500, E = 2.1e11, nu = 0.3, rho = 7890;
  constexpr unsigned int n = 8;
  constexpr double       h = a / 2 / n;

  unsigned int
  node(const unsigned int i, const unsigned int j)
  {
    return i + (n + 1) * j;
  }

  /** The quarter plate's mid-surface at height @p z as a Gmsh 2.2 shell model. */
  void
  write_gmsh_plate(const std::string &file, const double z, const bool t_joint = false, const bool triangle = false)
  {
    std::ofstream out(file);
    out.precision(17);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n1 5 \"clamped\"\n2 1 \"plating\"\n"
        << "$EndPhysicalNames\n$Nodes\n" << (n + 1) * (n + 1) + (t_joint ? n + 1 : 0) << '\n';
    for (unsigned int j = 0; j <= n; ++j)
      for (unsigned int i = 0; i <= n; ++i)
        out << 1 + node(i, j) << ' ' << i * h << ' ' << j * h << ' ' << z << '\n';
    if (t_joint) // a web standing on the line x = 4 h, over half the plate
      for (unsigned int j = 0; j <= n; ++j)
        out << 1 + (n + 1) * (n + 1) + j << ' ' << 4 * h << ' ' << j * h << ' ' << z + 0.4 << '\n';
    out << "$EndNodes\n$Elements\n" << n * n + 2 * n + (t_joint ? n / 2 : 0) + triangle << '\n';
    unsigned int number = 1;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i)
        out << number++ << " 3 2 1 1 " << 1 + node(i, j) << ' ' << 1 + node(i + 1, j) << ' ' << 1 + node(i + 1, j + 1)
            << ' ' << 1 + node(i, j + 1) << '\n';
    if (t_joint)
      for (unsigned int j = 0; j < n / 2; ++j)
        out << number++ << " 3 2 1 1 " << 1 + node(4, j) << ' ' << 1 + node(4, j + 1) << ' '
            << 2 + (n + 1) * (n + 1) + j << ' ' << 1 + (n + 1) * (n + 1) + j << '\n';
    if (triangle)
      out << number++ << " 2 2 1 1 1 2 11\n";
    for (unsigned int k = 0; k < n; ++k) // the clamped edges x = a/2 and y = a/2
      {
        out << number++ << " 1 2 5 1 " << 1 + node(n, k) << ' ' << 1 + node(n, k + 1) << '\n';
        out << number++ << " 1 2 5 1 " << 1 + node(k, n) << ' ' << 1 + node(k + 1, n) << '\n';
      }
    out << "$EndElements\n";
  }

  /** The same plate as an Abaqus deck of S4R shells, nodes on the lower face. */
  void
  write_abaqus_plate(const std::string &file)
  {
    std::ofstream out(file);
    out.precision(17);
    out << "*Heading\n*Node\n";
    for (unsigned int j = 0; j <= n; ++j)
      for (unsigned int i = 0; i <= n; ++i)
        out << 1 + node(i, j) << ", " << i * h << ", " << j * h << ", 0.\n";
    out << "*Element, type=S4R, elset=Plating\n";
    unsigned int number = 1;
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i)
        out << number++ << ", " << 1 + node(i, j) << ", " << 1 + node(i + 1, j) << ", " << 1 + node(i + 1, j + 1)
            << ", " << 1 + node(i, j + 1) << '\n';
    out << "*Nset, nset=Clamped\n";
    for (unsigned int k = 0; k <= n; ++k)
      out << 1 + node(n, k) << ", " << 1 + node(k, n) << (k < n ? ",\n" : "\n");
    out << "*Shell Section, elset=Plating, material=Steel, offset=SNEG\n" << t << ", 5\n";
  }

  /** An L of two 1 x 1 m plates folded by 90° about the y axis, 4 x 4 shells each. */
  void
  write_folded_plate(const std::string &file)
  {
    std::ofstream out(file);
    out.precision(17);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << 9 * 5 << '\n';
    // Node (i, j), i = 0..8 along the L: x = i/4 (i <= 4), then z = (i-4)/4 up.
    for (unsigned int j = 0; j <= 4; ++j)
      for (unsigned int i = 0; i <= 8; ++i)
        out << 1 + i + 9 * j << ' ' << (i <= 4 ? i / 4. : 1.) << ' ' << j / 4. << ' ' << (i <= 4 ? 0. : (i - 4) / 4.)
            << '\n';
    out << "$EndNodes\n$Elements\n" << 32 << '\n';
    unsigned int number = 1;
    for (unsigned int j = 0; j < 4; ++j)
      for (unsigned int i = 0; i < 8; ++i)
        out << number++ << " 3 0 " << 1 + i + 9 * j << ' ' << 2 + i + 9 * j << ' ' << 2 + i + 9 * (j + 1) << ' '
            << 1 + i + 9 * (j + 1) << '\n';
    out << "$EndElements\n";
  }

  std::string
  collision(const std::string &shape, const std::string &loads, const std::string &directory)
  {
    const double D     = E * t * t * t / (12 * (1 - nu * nu));
    const double omega = 35.99 / (a * a) * std::sqrt(D / (rho * t)); // first mode, clamped square
    const double ramp = 6 * M_PI / omega, end = ramp + 14 / omega;
    std::ostringstream text;
    text.precision(17);
    text << R"(
      set Mode = collision
      subsection Bodies
        set Names = plate
        subsection plate
          set Material model = linear elastic
          set Element technology = solid shell
          subsection Material models
            subsection linear elastic
              set Young's modulus = 2.1e11
              set Poisson's ratio = 0.3
              set Density = 7890
            end
          end
          )" << shape << R"(
          subsection Boundary conditions
            set Symmetry planes = x 0; y 0
            )" << loads << R"(
            set Pressure = )" << q << " * 0.5 * (1 - cos(3.141592653589793 * min(t / " << ramp << R"(, 1)))
            set Mass damping = )" << 2 * omega << R"(
          end
        end
      end
      subsection Contact
        set Interfaces = none
      end
      subsection Time
        set End time = )" << end << R"(
      end
      subsection Output
        set Directory = )" << directory << R"(
        set Overwrite existing output = true
        set Plots = false
        set Time history interval = 1000000
        set Probes = centre: plate: nearest 0 0 0.01
      end
    )";
    return text.str();
  }

  testing::TimeHistory
  run(const std::string &text, const std::string &directory)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm, {"plate"});
    prm.parse_input_from_string(text);
    Collision::Run run;
    run.parse_parameters(prm);
    std::ostringstream log;
    run.execute(log, MPI_COMM_WORLD);
    MPI_Barrier(MPI_COMM_WORLD);
    return testing::TimeHistory(directory + "/time_history.csv");
  }

  /** The entry and message with which parsing @p text is refused; "" if it is not. */
  std::string
  refusal(const std::string &text)
  {
    try
      {
        dealii::ParameterHandler prm;
        declare_parameters(prm, {"plate"});
        prm.parse_input_from_string(text);
        Collision::Run run;
        run.parse_parameters(prm);
      }
    catch (const InputError &error)
      {
        return error.entry_path() + ": " + error.reason();
      }
    return "";
  }

  std::string
  shell_shape(const std::string &file, const std::string &thickness)
  {
    return "set Shape = shell mesh\n subsection Shapes\n subsection shell mesh\n set File = " + file +
           "\n set Thicknesses = " + thickness + "\n end\n end";
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::string dir = "files." + std::to_string(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  std::filesystem::create_directories(dir);
  write_gmsh_plate(dir + "/plate.msh", t / 2);
  write_abaqus_plate(dir + "/plate.inp");

  const auto generated = run(collision("set Shape = block\n subsection Shapes\n subsection block\n set Size = 1.7, "
                                       "1.7, 0.02\n set Element size = 0.2125\n end\n end",
                                       "set Fixed nodes = plane x 1.7; plane y 1.7\n set Pressure boundaries = 5",
                                       "generated"),
                             "generated");
  const auto gmsh = run(collision(shell_shape(dir + "/plate.msh", "plating: 0.02"),
                                  "set Fixed nodes = boundary 5\n set Pressure boundaries = 1", "gmsh"),
                        "gmsh");
  const auto abaqus = run(collision(shell_shape(dir + "/plate.inp", ""),
                                    "set Fixed nodes = boundary 3\n set Pressure boundaries = 1", "abaqus"),
                          "abaqus");
  if (root)
    {
      const double D      = E * t * t * t / (12 * (1 - nu * nu));
      const double theory = 0.00126 * q * std::pow(a, 4) / D;
      const auto  &g = generated.rows.back();
      const double w = -generated(g, "uz:centre");
      check(testing::relatively_close(w, theory, 0.05),
            "generated block: centre deflection " + fmt(w * 1e3, 4) + " mm, Timoshenko " + fmt(theory * 1e3, 4) +
              " mm (" + fmt(100 * (w / theory - 1), 2) + " %, within 5 %)");
      for (const auto &[name, history] : {std::pair<std::string, const testing::TimeHistory *>{"Gmsh", &gmsh},
                                          {"Abaqus (SNEG offset, node-set edges)", &abaqus}})
        {
          const auto  &r     = history->rows.back();
          const double error = std::max({std::abs((*history)(r, "uz:centre") / generated(g, "uz:centre") - 1),
                                         std::abs((*history)(r, "elastic") / generated(g, "elastic") - 1),
                                         std::abs((*history)(r, "external_work") / generated(g, "external_work") - 1)});
          check(error < 1e-9, name + " shell model: centre deflection, elastic energy and pressure work equal "
                                     "the generated block's within 1e-9 (" + fmt(error, 1) + ")");
        }
    }

  // The fold keeps the plates' thickness: volume = area x t.
  {
    write_folded_plate(dir + "/folded.msh");
    auto model              = Geometry::read_gmsh_shells(dir + "/folded.msh");
    model.part_thickness[0] = 0.05;
    dealii::Triangulation<3> tria;
    model.extrude(1, 2).create_triangulation(tria);
    double volume = 0;
    for (const auto &cell : tria.active_cell_iterators())
      volume += cell->measure();
    if (root)
      check(std::abs(volume - 2 * 0.05) < 1e-14,
            "L-shaped plate folded by 90°, t = 50 mm: extruded volume " + fmt(volume, 12) + " m³ = 2 m² x t");
  }

  // A web over half the plate: its joint's split runs on through the
  // plate to the free edge; the volume counts the joint once.
  {
    write_gmsh_plate(dir + "/t_joint.msh", t / 2, true);
    auto model              = Geometry::read_gmsh_shells(dir + "/t_joint.msh");
    model.part_thickness[0] = t;
    dealii::Triangulation<3> tria;
    model.extrude(1, 2).create_triangulation(tria);
    double volume = 0;
    for (const auto &cell : tria.active_cell_iterators())
      volume += cell->measure();
    const double expected = a / 2 * a / 2 * t + (0.4 - t / 2) * (n / 2 * h) * t;
    if (root)
      check(std::abs(volume - expected) < 1e-12,
            "a web standing on half the plate (its joint line ends inside it): extruded, volume " +
              fmt(volume, 10) + " m³ = plate + web above the plate's face (" + fmt(expected, 10) + ")");
  }

  // Refusals.
  write_gmsh_plate(dir + "/triangle.msh", t / 2, false, true);
  const auto body = [&](const std::string &shape) {
    return "set Mode = collision\nsubsection Bodies\nset Names = plate\nsubsection plate\n" + shape + "\nend\nend\n";
  };
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> refused = {
    {"a part without thickness", body(shell_shape(dir + "/plate.msh", "")),
     {"Shapes/shell mesh/Thicknesses", "plating", "no thickness"}},
    {"a thickness for a part the file lacks", body(shell_shape(dir + "/plate.msh", "plating: 0.02, web: 0.014")),
     {"Shapes/shell mesh/Thicknesses", "no part 'web'", "its parts: plating"}},
    {"a triangle", body(shell_shape(dir + "/triangle.msh", "plating: 0.02")),
     {"Shapes/shell mesh/File", "triangle.msh", "3-node triangle", "4-node quadrilaterals"}}};
  for (const auto &[what, text, words] : refused)
    {
      const std::string message = refusal(text);
      bool              ok      = !message.empty();
      for (const auto &word : words)
        ok = ok && message.find(word) != std::string::npos;
      if (root)
        check(ok, "refused, " + what + ": " + message);
    }

  MPI_Barrier(MPI_COMM_WORLD);
  if (testing::failures() == 0)
    {
      std::filesystem::remove_all(dir);
      if (root)
        for (const std::string d : {"generated", "gmsh", "abaqus"})
          std::filesystem::remove_all(d);
    }
  return testing::finish();
}
