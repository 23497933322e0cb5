// Clean failure (doc/running.md, "When a run fails"). Each case forces one
// way for a run to go wrong and checks that ice-impact stops with a
// non-zero exit and a message naming the step, the time, the cell (body,
// component, reference position) and the cause, after writing the failed
// state and the last good one (VTU and checkpoint), and that the
// checkpoint resumes:
//  - NaN (solver level: the input checks keep every parameter finite): a
//    NaN put into one element's hourglass forces is reported in the next
//    step, as a non-finite velocity, with the element's body and component;
//  - an inverted element: an initial velocity of 1e5 m/s towards the held
//    face crushes the first layer in one step; resumed unchanged it fails
//    again in the same step (the checkpoint is the state before it);
//  - an energy blow-up: the check itself, with a limit (1e-12) that any
//    run's round-off exceeds; resumed with the check off it finishes;
//  - SIGTERM: a checkpoint and exit status 128 + 15; resumed, the run
//    finishes with the same time history as an uninterrupted one.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <thread>

#include "tests.h"

using testing::check;
namespace fs = std::filesystem;

namespace
{
  std::pair<int, std::string>
  ice_impact(std::vector<std::string> args)
  {
    args.insert(args.begin(), "ice-impact");
    std::ostringstream captured, quiet;
    std::streambuf *   old_err = std::cerr.rdbuf(captured.rdbuf());
    std::streambuf *   old_out = std::cout.rdbuf(quiet.rdbuf());
    std::vector<char *> argv;
    for (auto &a : args)
      argv.push_back(a.data());
    const int code = IceImpact::run_command_line(argv.size(), argv.data(), "ice-impact", "");
    std::cerr.rdbuf(old_err);
    std::cout.rdbuf(old_out);
    return {code, captured.str() + quiet.str()};
  }

  /** A 0.2 m block of ice held at z = 0, with @p settings added. */
  std::string
  write_prm(const std::string &name, const std::string &settings)
  {
    std::ofstream(name + ".prm") << R"(
      set Mode = collision
      subsection Bodies
        subsection iceberg
          set Shape = block
          subsection Shapes
            subsection block
              set Size = 0.2, 0.2, 0.2
              set Element size = 0.05
            end
          end
          subsection Temperature profile
            set Model = constant
            set Surface temperature = -1
          end
          subsection Boundary conditions
            set Fixed nodes = plane z 0
          end
        end
      end
      subsection Contact
        set Interfaces = none
      end
      subsection Time
        set End time = 2e-4
      end
      subsection Output
        set Directory = )" << name << R"(
        set Plots = false
        set Time history interval = 5
      end
    )" << settings;
    fs::remove_all(name);
    return name + ".prm";
  }

  /** Step number in a checkpoint's solver.txt. */
  unsigned int
  checkpoint_step(const std::string &folder)
  {
    std::ifstream in(folder + "/checkpoint/solver.txt");
    std::string   line;
    while (std::getline(in, line))
      if (line.rfind("step ", 0) == 0)
        return std::stoul(line.substr(line.rfind(' ') + 1));
    return ~0u;
  }

  void
  edit_parameters(const std::string &folder, const std::string &from, const std::string &to)
  {
    std::ifstream      in(folder + "/parameters.prm");
    std::ostringstream text;
    text << in.rdbuf();
    in.close();
    const std::string edited = std::regex_replace(text.str(), std::regex(from), to);
    check(edited != text.str(), folder + ": parameters.prm edited for the resume");
    std::ofstream(folder + "/parameters.prm") << edited;
  }

  /** The failure checks common to all instabilities; returns the failed step. */
  unsigned int
  check_failure(const std::string &name, const std::pair<int, std::string> &result,
                const std::string &cause)
  {
    const auto &[code, message] = result;
    check(code == 3, name + ": exit status 3 (got " + std::to_string(code) + ")");
    std::smatch      match;
    const std::regex fields("unstable in step ([0-9]+) \\(t = [-+.e0-9]+ s\\): (.*), in the element of "
                            "body 'iceberg', component '[^']+', reference position \\([^)]*\\) m");
    const bool found = std::regex_search(message, match, fields);
    check(found, name + ": message names step, time, body, component and position");
    check(message.find(cause) != std::string::npos, name + ": message names the cause '" + cause + "'");
    const unsigned int step = found ? std::stoul(match[1]) : 0;
    bool failed_vtu = false;
    for (const auto &entry : fs::directory_iterator(name))
      failed_vtu = failed_vtu || entry.path().filename().string().rfind("failed_state", 0) == 0;
    check(failed_vtu, name + ": the failed state written as VTU");
    check(fs::exists(name + "/solution.pvd") &&
            std::ifstream(name + "/solution.pvd").rdbuf() != nullptr,
          name + ": the last good state written as VTU (solution.pvd)");
    check(found && checkpoint_step(name) + (cause.find("energy") != std::string::npos ? 0 : 1) == step,
          name + ": the checkpoint holds the last good step");
    testing::log() << "  " << name << ": " << cause << " in step " << step << '\n';
    return step;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  {
    // NaN: parameter checks keep every input finite, so the NaN is put
    // into one element's hourglass forces; the solver must name it.
    dealii::ParameterHandler prm;
    IceImpact::read_parameters(prm, write_prm("failure_nan", ""), true);
    IceImpact::Collision::Run run;
    run.parse_parameters(prm);
    auto solver = run.make_solver(MPI_COMM_WORLD);
    solver->advance();
    auto &elements = solver->get_elements();
    elements.hourglass[elements.size() / 2][0] = std::numeric_limits<double>::quiet_NaN();
    std::string message;
    try
      {
        solver->advance();
      }
    catch (const IceImpact::Solver::InstabilityError &error)
      {
        message = error.what();
        check(error.step == 2 && error.cause == "the velocity became NaN or infinite",
              "failure_nan: InstabilityError of step 2, cause 'the velocity became NaN or infinite'");
      }
    check(message.find("in step 2 (t = ") != std::string::npos &&
            message.find("body 'iceberg', component '") != std::string::npos &&
            message.find("reference position (") != std::string::npos,
          "failure_nan: message names step, time, body, component and position");
    testing::log() << "  failure_nan: " << message.substr(0, message.find(';')) << '\n';
  }
  {
    const auto file = write_prm("failure_inverted", R"(
      subsection Bodies
        subsection iceberg
          subsection Boundary conditions
            set Initial velocity = 0, 0, -1e5
          end
        end
      end)");
    const unsigned int step = check_failure("failure_inverted", ice_impact({file}),
                                            "an element turned inside out");
    const auto again = ice_impact({"--resume", "failure_inverted"});
    check(again.first == 3 && again.second.find("step " + std::to_string(step) + " ") != std::string::npos,
          "failure_inverted: resumed unchanged, it fails again in the same step");
  }
  {
    const auto file = write_prm("failure_energy", R"(
      subsection Bodies
        subsection iceberg
          subsection Boundary conditions
            set Initial velocity = 0, 0, -1
          end
        end
      end
      subsection Time
        set Energy error limit = 1e-12
      end)");
    check_failure("failure_energy", ice_impact({file}), "the energy balance error reached");
    edit_parameters("failure_energy", "(Energy error limit *= *)1e-12", "$1 0");
    check(ice_impact({"--resume", "failure_energy"}).first == 0,
          "failure_energy: resumed with the check off, the run finishes");
  }
  {
    const std::string longer = R"(
      subsection Bodies
        subsection iceberg
          subsection Boundary conditions
            set Initial velocity = 0, 0, -1
          end
        end
      end
      subsection Time
        set End time = 0.1
      end)";
    check(ice_impact({write_prm("uninterrupted", longer)}).first == 0, "sigterm: reference run");
    const auto file = write_prm("failure_sigterm", longer);
    // The signal arrives when the run is well under way (200 rows of 5 steps).
    std::thread sender([]() {
      const auto rows = []() {
        std::ifstream in("failure_sigterm/time_history.csv");
        return std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
      };
      while (rows() < 200)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      std::raise(SIGTERM);
    });
    const auto [code, message] = ice_impact({file});
    sender.join();
    check(code == 128 + SIGTERM, "sigterm: exit status 143 (got " + std::to_string(code) + ")");
    check(message.find("stopped by signal 15") != std::string::npos &&
            message.find("--resume failure_sigterm") != std::string::npos,
          "sigterm: message names the signal and how to resume");
    const unsigned int step = checkpoint_step("failure_sigterm");
    check(step > 0 && step < 1000000, "sigterm: checkpoint written mid-run");
    check(ice_impact({"--resume", "failure_sigterm"}).first == 0, "sigterm: resumed, the run finishes");
    std::ifstream a("uninterrupted/time_history.csv"), b("failure_sigterm/time_history.csv");
    std::stringstream ta, tb;
    ta << a.rdbuf();
    tb << b.rdbuf();
    check(ta.str() == tb.str() && !ta.str().empty(),
          "sigterm: the resumed time history equals the uninterrupted one");
  }
  for (const char *name : {"failure_nan", "failure_inverted", "failure_energy", "failure_sigterm", "uninterrupted"})
    fs::remove_all(name);
  return testing::finish();
}
