// Bad input (doc/running.md): every file in tests/bad_input/ is malformed in one
// way; ice-impact must reject it with a non-zero exit and a message that
// names the file and the offending parameter (the text after "# expect:" on
// the file's first line), before writing anything. Other files there (a
// malformed mesh) are copied beside them. Also: a missing file, and an
// earlier run's results are never overwritten unless asked.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <fstream>
#include <sstream>

#include "tests.h"

using testing::check;
namespace fs = std::filesystem;

namespace
{
  // Run ice-impact on @p file; returns exit code and standard error.
  std::pair<int, std::string>
  run(const std::string &file, const std::string &extra_setting = "")
  {
    std::string path = file;
    if (!extra_setting.empty())
      {
        path = fs::path(file).filename().string();
        std::ifstream     in(file);
        std::ostringstream text;
        text << in.rdbuf() << '\n' << extra_setting << '\n';
        std::ofstream(path) << text.str();
      }
    std::ostringstream captured;
    std::streambuf *   old = std::cerr.rdbuf(captured.rdbuf());
    std::ostringstream quiet;
    std::streambuf *   old_out = std::cout.rdbuf(quiet.rdbuf());
    std::vector<std::string> args = {"ice-impact", path};
    std::vector<char *>      argv;
    for (auto &a : args)
      argv.push_back(a.data());
    const int code = IceImpact::run_command_line(argv.size(), argv.data(), "ice-impact", "");
    std::cerr.rdbuf(old);
    std::cout.rdbuf(old_out);
    return {code, captured.str()};
  }

  // The message without what depends on the machine: the source folder and
  // the memory available now.
  std::string
  strip_directory(std::string message)
  {
    const std::string dir = std::string(SOURCE_DIR) + "/";
    for (std::size_t at; (at = message.find(dir)) != std::string::npos;)
      message.erase(at, dir.size());
    return std::regex_replace(message, std::regex("than the [0-9.e+]+ GB this machine"),
                              "than the <available> GB this machine");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  std::vector<fs::path> files;
  for (const auto &entry : fs::directory_iterator(fs::path(SOURCE_DIR) / "bad_input"))
    if (entry.path().extension() == ".prm")
      files.push_back(entry.path());
    else
      fs::copy_file(entry.path(), entry.path().filename(), fs::copy_options::overwrite_existing);
  std::sort(files.begin(), files.end());
  check(files.size() >= 8, std::to_string(files.size()) + " malformed parameter files");

  const std::string output_setting =
    "subsection Output\n  set Directory = bad_input_output\nend";
  for (const auto &file : files)
    {
      std::ifstream in(file);
      std::string   first;
      std::getline(in, first);
      const std::string expected = first.substr(first.find(':') + 2);
      const auto [code, message] = run(file.string(), output_setting);
      const std::string name     = file.filename().string();
      check(code != 0, name + ": non-zero exit");
      check(message.find(expected) != std::string::npos, name + ": message names '" + expected + "'");
      check(message.find(name) != std::string::npos, name + ": message names the file");
      check(!fs::exists("bad_input_output"), name + ": nothing written");
      testing::log() << strip_directory(message);
    }

  {
    const auto [code, message] = run("no_such_file.prm");
    check(code != 0 && message.find("no_such_file.prm") != std::string::npos &&
            message.find("cannot open") != std::string::npos,
          "missing parameter file reported");
    testing::log() << message;
  }

  // ice-impact-material (the material-point mode forced, no 'Mode' in the
  // file) on the material-point layout of an earlier version.
  {
    std::ofstream("old_material_point.prm") << "subsection Temperature profile\nend\n";
    std::ostringstream captured;
    std::streambuf *   old = std::cerr.rdbuf(captured.rdbuf());
    std::vector<std::string> args = {"ice-impact-material", "old_material_point.prm"};
    std::vector<char *>      argv;
    for (auto &a : args)
      argv.push_back(a.data());
    const int code =
      IceImpact::run_command_line(argv.size(), argv.data(), "ice-impact-material", "material point");
    std::cerr.rdbuf(old);
    check(code != 0 && captured.str().find("now goes into 'Material point/Temperature profile'") !=
                         std::string::npos,
          "ice-impact-material: an old-layout file is told where 'Temperature profile' moved");
    testing::log() << captured.str();
  }

  // A finished run's folder is not overwritten unless asked.
  {
    std::ofstream("first_run.prm") << "set Mode = material point\n"
                                      "subsection Output\n  set Directory = kept_results\n"
                                      "  set Plots = false\nend\n"
                                      "subsection Material point\n  set Load paths = uniaxial stress\nend\n";
    const auto first = run("first_run.prm");
    check(first.first == 0, "a good run succeeds");
    const auto time = fs::last_write_time("kept_results/uniaxial_stress_T-1.csv");
    const auto second = run("first_run.prm");
    check(second.first != 0 && second.second.find("Output/Directory") != std::string::npos &&
            second.second.find("Overwrite existing output") != std::string::npos,
          "second run into the same folder refused, naming 'Output/Directory'");
    check(fs::last_write_time("kept_results/uniaxial_stress_T-1.csv") == time,
          "earlier results untouched");
    testing::log() << second.second;
    fs::remove_all("kept_results");
  }
  return testing::finish();
}
