#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/collision/parameter_template.h>
#include <ice_impact/config.h>
#include <ice_impact/material/material_model.h>
#include <ice_impact/material_point/material_point_run.h>
#include <ice_impact/temperature/temperature_profile.h>
#include <ice_impact/utilities/input_error.h>
#include <ice_impact/utilities/output_files.h>
#include <ice_impact/utilities/shared_libraries.h>
#include <ice_impact/utilities/warnings.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace IceImpact
{
  namespace
  {
    void
    print_usage(std::ostream &out, const std::string &program)
    {
      out << "Usage: " << program << " [options] FILE.prm\n"
          << "       " << program << " --resume DIR\n"
          << "\n"
          << "Runs the scenario described by the parameter file FILE.prm\n"
          << "(deal.II ParameterHandler format). Results go to the folder named in\n"
          << "'Output/Directory'; an existing, non-empty folder is only replaced if\n"
          << "'Output/Overwrite existing output = true'.\n"
          << "\n"
          << "Options:\n"
          << "  -h, --help                  show this text and exit\n"
          << "  --resume DIR                continue the run whose results are in DIR from\n"
          << "                              its last checkpoint, with DIR/parameters.prm\n"
          << "  --print-parameters [FILE]   write every parameter with its default and\n"
          << "                              documentation (a ready-to-edit annotated\n"
          << "                              parameter file) to FILE or standard output\n"
          << "  --bodies A,B,...            with --print-parameters: a file for the\n"
          << "                              collision of these bodies, with a subsection\n"
          << "                              for each and the contact between them set\n"
          << "  --version                   print the version and exit\n"
          << "\n"
          << "Modes ('set Mode = ...' at the top of the file):\n"
          << "  collision        an iceberg struck by a rigid plate (default)\n"
          << "  material point   drive one material point along stress/strain paths\n"
          << "\n"
          << "Runs on N MPI ranks with: mpirun -n N " << program << " FILE.prm\n"
          << "\n"
          << "Example: " << program << " prm/sphere_rigid_plate_constant.prm\n";
    }

    /**
     * Every parameter with its default, or (with @p bodies) the template for
     * a collision of those bodies; to @p filename, or standard output.
     */
    int
    print_parameters(const std::string &filename, const std::string &bodies, const std::string &program)
    {
      std::ostringstream text;
      try
        {
          if (bodies.empty())
            {
              dealii::ParameterHandler prm;
              declare_parameters(prm);
              prm.print_parameters(text, dealii::ParameterHandler::PRM);
            }
          else
            Collision::write_parameter_template(text, dealii::Utilities::split_string_list(bodies));
        }
      catch (const InputError &error)
        {
          std::cerr << program << ": --bodies '" << bodies << "': " << error.reason() << '\n';
          return 2;
        }
      if (filename.empty())
        {
          std::cout << text.str();
          return 0;
        }
      // Written whole or not at all.
      const std::string partial = filename + ".part";
      {
        std::ofstream out(partial);
        out << text.str();
        if (!out.flush())
          {
            std::cerr << program << ": cannot write '" << filename << "'\n";
            std::filesystem::remove(partial);
            return 1;
          }
      }
      std::filesystem::rename(partial, filename);
      return 0;
    }
  } // namespace


  void
  declare_parameters(dealii::ParameterHandler &prm, const std::vector<std::string> &body_names)
  {
    prm.declare_entry("Mode", "collision", dealii::Patterns::Selection("collision|material point"),
                      "What to run. 'collision': bodies in contact (an iceberg struck by "
                      "a rigid plate or a hull), explicit dynamics (subsections 'Bodies', "
                      "'Contact', ...). "
                      "'material point': one material point along prescribed "
                      "stress/strain paths (subsection 'Material point').");
    declare_shared_libraries(prm);
    OutputSettings::declare_parameters(prm, "output");
    MaterialPoint::Run::declare_parameters(prm);
    Collision::Run::declare_parameters(prm, body_names);
  }


  void
  read_parameters(dealii::ParameterHandler &prm, const std::string &input, const bool is_file)
  {
    // Plugins register on loading, so before anything is declared.
    load_shared_libraries(input, is_file);
    declare_parameters(prm, Collision::body_names(input, is_file));
    if (is_file)
      prm.parse_input(input, "", /*skip_undefined=*/false, /*assert_mandatory=*/true);
    else
      prm.parse_input_from_string(input, "", /*skip_undefined=*/false);
  }


  namespace
  {
    /** What the command line asks for: a file to run, or an exit status at once. */
    struct CommandLine
    {
      std::string input_file, resume_directory;
      int         exit_status = -1; ///< >= 0: exit with it (help, version, a usage error)
      bool        print_parameters = false;
      std::string parameter_file_to_write; ///< of --print-parameters; empty: standard output
      std::string template_bodies;         ///< of --bodies
    };

    CommandLine
    parse_command_line(int argc, char **argv, const std::string &program_name, const bool root)
    {
      CommandLine line;
      const auto  usage_error = [&](const std::string &message) {
        if (root)
          std::cerr << program_name << message;
        line.exit_status = 2;
        return line;
      };
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          if (arg == "--resume")
            {
              if (i + 1 >= argc || !line.input_file.empty())
                return usage_error(": --resume needs the output folder of the run (and no parameter "
                                   "file: it uses the folder's parameters.prm)\n");
              line.resume_directory = argv[++i];
              line.input_file       = line.resume_directory + "/parameters.prm";
              continue;
            }
          if (arg == "-h" || arg == "--help" || arg == "--version")
            {
              if (root && arg == "--version")
                std::cout << program_name << " " << ICE_IMPACT_VERSION << '\n';
              else if (root)
                print_usage(std::cout, program_name);
              line.exit_status = 0;
              return line;
            }
          if (arg == "--print-parameters")
            {
              line.print_parameters = true;
              if (i + 1 < argc && argv[i + 1][0] != '-')
                line.parameter_file_to_write = argv[++i];
              continue;
            }
          if (arg == "--bodies")
            {
              if (i + 1 >= argc || argv[i + 1][0] == '-')
                return usage_error(": --bodies needs the names of the bodies, e.g. --bodies iceberg,hull\n");
              line.template_bodies = argv[++i];
              continue;
            }
          if (!arg.empty() && arg[0] == '-')
            {
              usage_error(": unknown option '" + arg + "'\n\n");
              if (root)
                print_usage(std::cerr, program_name);
              return line;
            }
          if (!line.input_file.empty())
            return usage_error(line.resume_directory.empty() ? ": only one parameter file may be given\n" :
                                                               ": --resume takes no parameter file\n");
          line.input_file = arg;
        }
      if (!line.template_bodies.empty() && !line.print_parameters)
        return usage_error(": --bodies goes with --print-parameters\n");
      if (line.print_parameters)
        {
          if (!line.input_file.empty())
            return usage_error(": --print-parameters runs nothing: give no parameter file to run\n");
          line.exit_status =
            root ? print_parameters(line.parameter_file_to_write, line.template_bodies, program_name) : 0;
          return line;
        }
      if (!line.resume_directory.empty() && !std::filesystem::is_directory(line.resume_directory))
        return usage_error(": --resume: '" + line.resume_directory + "' is not a folder of results\n");
      if (line.input_file.empty())
        {
          if (root)
            print_usage(std::cerr, program_name);
          line.exit_status = 2;
        }
      return line;
    }

    /** Read the parameter file and run the mode it names (or @p forced_mode). */
    void
    run_parameter_file(const CommandLine &line, const std::string &forced_mode, const bool root)
    {
      if (!std::filesystem::is_regular_file(line.input_file))
        throw std::runtime_error("cannot open the file (it does not exist or is not a regular file)");
      dealii::ParameterHandler prm;
      read_parameters(prm, line.input_file, /*is_file=*/true);
      const std::string mode = forced_mode.empty() ? prm.get("Mode") : forced_mode;
      if (mode == "material point")
        {
          MaterialPoint::Run run;
          run.parse_parameters(prm);
          if (root)
            run.execute(std::cout);
          return;
        }
      if (!line.resume_directory.empty())
        {
          // The run continues where its results are, wherever it was told
          // to write them first.
          prm.enter_subsection("Output");
          prm.set("Directory", line.resume_directory);
          prm.leave_subsection();
        }
      Collision::Run run;
      run.parse_parameters(prm);
      run.execute(std::cout, MPI_COMM_WORLD, !line.resume_directory.empty());
    }
  } // namespace


  int
  run_command_line(int argc, char **argv, const std::string &program_name, const std::string &forced_mode)
  {
    const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    if (!root)
      set_warning_sink([](const std::string &) {});
    const CommandLine line = parse_command_line(argc, argv, program_name, root);
    if (line.exit_status >= 0)
      return line.exit_status;
    // The exit status says what went wrong (doc/running.md, "When a run fails").
    const auto report = [&](const std::string &message) {
      if (root)
        std::cerr << program_name << ": " << message << '\n';
    };
    try
      {
        run_parameter_file(line, forced_mode, root);
        return 0;
      }
    catch (const Collision::RunInterrupted &interrupted)
      {
        report(interrupted.what());
        return 128 + interrupted.signal;
      }
    catch (const Solver::InstabilityError &error)
      {
        report(error.what());
        return 3;
      }
    catch (const InputError &error)
      {
        report(describe_input_error(error, line.input_file, forced_mode));
        return 1;
      }
    catch (const dealii::ExceptionBase &error)
      {
        report(describe_input_error(error, line.input_file, forced_mode));
        return 1;
      }
    catch (const std::exception &error)
      {
        report("error while running '" + line.input_file + "':\n  " + error.what());
        return 1;
      }
  }
} // namespace IceImpact
