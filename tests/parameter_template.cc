// The parameter file for several bodies (doc/running.md, "A file for
// several bodies"): `ice-impact --print-parameters FILE --bodies a,b`.
// References:
//  - the command line writes the file and exits 0; --bodies without
//    --print-parameters, and names that cannot name bodies (twice, 'all'),
//    exit non-zero and write nothing;
//  - the file for two bodies parses as a complete parameter file (every
//    entry declared, nothing undefined) and runs as written but for a
//    coarser mesh and a shorter end time: the first hemisphere, at 2 m/s,
//    meets the second through 'two surface' contact and pushes it; the
//    two bodies' momentum is conserved (no support, no gravity) to 1e-8,
//    starting from m v = -K0 (K0 = ½ m v², v = 2 m/s down); the energy
//    balance closes to 1e-3;
//  - the file for three bodies parses, with 'single surface' over all.
// Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/collision/parameter_template.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests.h"
#include "time_history.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  int
  command_line(std::vector<std::string> arguments)
  {
    arguments.insert(arguments.begin(), "ice-impact");
    std::vector<char *> argv;
    for (std::string &a : arguments)
      argv.push_back(a.data());
    return run_command_line(argv.size(), argv.data(), "ice-impact", "");
  }

  std::string
  read_file(const std::string &name)
  {
    std::ifstream      in(name);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::filesystem::remove("two_bodies.prm");
  std::filesystem::remove("bad.prm");

  // The command line.
  const int status = command_line({"--print-parameters", "two_bodies.prm", "--bodies", "iceberg,hull"});
  MPI_Barrier(MPI_COMM_WORLD);
  std::ostringstream expected;
  Collision::write_parameter_template(expected, {"iceberg", "hull"});
  const std::string written = read_file("two_bodies.prm");
  const int twice    = command_line({"--print-parameters", "bad.prm", "--bodies", "a,a"});
  const int reserved = command_line({"--print-parameters", "bad.prm", "--bodies", "ice,all"});
  const int alone    = command_line({"--bodies", "a,b"});
  MPI_Barrier(MPI_COMM_WORLD);
  if (root)
    {
      check(status == 0 && written == expected.str(),
            "--print-parameters two_bodies.prm --bodies iceberg,hull: exit 0, the template written");
      check(twice != 0 && reserved != 0 && alone != 0 && !std::filesystem::exists("bad.prm"),
            "--bodies a,a / ice,all / without --print-parameters: exit " + std::to_string(twice) + ", " +
              std::to_string(reserved) + ", " + std::to_string(alone) + ", nothing written");
    }

  // The two-body file runs.
  {
    dealii::ParameterHandler prm;
    read_parameters(prm, written, /*is_file=*/false);
    prm.enter_subsection("Bodies");
    for (const std::string body : {"iceberg", "hull"})
      {
        prm.enter_subsection(body);
        prm.enter_subsection("Shapes");
        prm.enter_subsection("sphere");
        prm.set("Element size", "0.25");
        prm.leave_subsection();
        prm.leave_subsection();
        prm.leave_subsection();
      }
    prm.leave_subsection();
    prm.enter_subsection("Time");
    prm.set("End time", "0.08");
    prm.leave_subsection();
    prm.enter_subsection("Output");
    prm.set("Directory", "parameter_template_output");
    prm.set("Overwrite existing output", "true");
    prm.set("Plots", "false");
    prm.set("VTU interval", "0");
    prm.leave_subsection();
    Collision::Run run;
    run.parse_parameters(prm);
    std::ostringstream log;
    run.execute(log, MPI_COMM_WORLD);
    MPI_Barrier(MPI_COMM_WORLD);
    if (root)
      {
        const testing::TimeHistory history("parameter_template_output/time_history.csv");
        const auto                &first = history.rows.front(), &last = history.rows.back();
        double                     most  = 0;
        for (const auto &row : history.rows)
          most = std::max(most, history(row, "contact_nodes:two_surface"));
        const double p0 = history(first, "momentum_z:iceberg") + history(first, "momentum_z:hull");
        const double p1 = history(last, "momentum_z:iceberg") + history(last, "momentum_z:hull");
        const double k0 = history(first, "kinetic");
        check(most > 0 && history(last, "momentum_z:hull") < 0.05 * p0,
              "two bodies: the iceberg meets the hull through 'two surface' (up to " + fmt(most, 3) +
                " nodes) and pushes it down (" + fmt(100 * history(last, "momentum_z:hull") / p0, 2) +
                " % of the momentum passed on)");
        // Within the 9 digits time_history.csv holds.
        check(testing::relatively_close(p0, -k0, 1e-8) && testing::relatively_close(p1, p0, 1e-8),
              "momentum conserved: " + fmt(p0, 8) + " -> " + fmt(p1, 8) + " kg m/s (m v = -K0 at 2 m/s)");
        check(std::abs(history(last, "energy_error")) < 1e-3,
              "energy balance " + fmt(100 * history(last, "energy_error"), 2) + " %");
      }
  }

  // Three bodies: one 'single surface' interface over all of them.
  {
    std::ostringstream text;
    Collision::write_parameter_template(text, {"a", "b", "c"});
    dealii::ParameterHandler prm;
    read_parameters(prm, text.str(), /*is_file=*/false);
    prm.enter_subsection("Bodies");
    const std::string names = prm.get("Names");
    prm.enter_subsection("c");
    prm.enter_subsection("Placement");
    const std::string placement = prm.get("Translation");
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
    prm.enter_subsection("Contact");
    const std::string interfaces = prm.get("Interfaces");
    prm.enter_subsection("single surface");
    const std::string over = prm.get("Bodies");
    prm.leave_subsection();
    prm.leave_subsection();
    if (root)
      check(names == "a, b, c" && interfaces == "single surface" && over == "all" && placement == "0, 0, -2.2",
            "three bodies: Names '" + names + "', Interfaces '" + interfaces + "' over '" + over +
              "', c placed at (" + placement + ")");
  }

  if (root && testing::failures() == 0)
    {
      std::filesystem::remove_all("parameter_template_output");
      std::filesystem::remove("two_bodies.prm");
    }
  return testing::finish();
}
