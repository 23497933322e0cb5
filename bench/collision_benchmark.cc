// Cost of the explicit loop in ns per element-cycle, total and split into
// internal force (element kinematics, hourglass, forces), constitutive update,
// contact, erosion/redistribution, nodal update and output, for two cases:
//
//   block   the peer case "ice block crush": 32 x 32 x 32 hexahedra of 0.05 m
//           (a 1.6 m cube) of Table 1 ice at -1 C, bottom fixed, top driven
//           down at 2 m/s for 0.024 s (about 2 200 steps)
//   sphere  the paper's 50 mm spherical iceberg struck by the rigid plate at
//           2 m/s, for a fixed number of steps (default 500)
//   sphere-self  the same with the eroding self-contact of the ice (the
//           paper's contact set-up, Contact/Interfaces = rigid plate, single
//           surface)
//
//   cmake --build build --target collision-benchmark
//   mpirun -n N build/bench/collision-benchmark block|sphere|sphere-self [steps]

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

using namespace IceImpact;

namespace
{
  const char *block_case = R"(
    set Mode = collision
    subsection Bodies
      subsection iceberg
        set Shape = block
        subsection Shapes
          subsection block
            set Size = 1.6, 1.6, 1.6
            set Element size = 0.05
          end
        end

        subsection Temperature profile
          set Model = constant
          set Surface temperature = -1
        end

        subsection Boundary conditions
          set Fixed nodes = plane z 0
          set Driven nodes = plane z 1.6
          set Driven velocity = 0, 0, -2
        end
      end
    end

    subsection Contact
      set Interfaces = none
    end
    subsection Time
      set End time = 0.024
    end
  )";

  const char *sphere_case = R"(
    set Mode = collision
    subsection Bodies
      subsection iceberg
        set Shape = sphere
        subsection Shapes
          subsection sphere
            set Radius = 1
            set Element size = 0.05
          end
        end

        subsection Temperature profile
          set Model = linear
          set Surface temperature = -8
          set Core temperature = -16
        end

        subsection Boundary conditions
          set Fixed nodes = boundary 1
        end
      end
    end

    subsection Contact
      subsection rigid plate
        set Point = 0, 0, -1
        set Velocity = 0, 0, 2
      end
    end
    subsection Time
      set End time = 1
    end
  )";
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool        root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  const std::string name = argc > 1 ? argv[1] : "block";
  if (name != "block" && name != "sphere" && name != "sphere-self")
    {
      if (root)
        std::cerr << "usage: collision-benchmark block|sphere|sphere-self [steps]\n";
      return 2;
    }
  const unsigned int max_steps = argc > 2 ? std::atoi(argv[2]) : (name == "block" ? 1000000 : 500);

  dealii::ParameterHandler prm;
  declare_parameters(prm);
  prm.parse_input_from_string(name == "block" ? block_case : sphere_case);
  if (name == "sphere-self")
    {
      prm.enter_subsection("Contact");
      prm.set("Interfaces", "rigid plate, single surface");
      prm.leave_subsection();
    }
  Collision::Run run;
  run.parse_parameters(prm);

  auto       solver = run.make_solver(comm);
  const auto start  = std::chrono::steady_clock::now();
  while (!solver->finished() && solver->get_step() < max_steps)
    solver->advance();
  const double loop =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // One VTU snapshot, timed separately (output cost per element-cycle of a
  // run writing every 1000 steps).
  const std::string dir = "collision_benchmark_output";
  if (root)
    std::filesystem::create_directories(dir);
  MPI_Barrier(comm);
  const auto out_start = std::chrono::steady_clock::now();
  solver->write_vtu(dir, "benchmark", 0);
  const double output =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - out_start).count();

  const auto & t      = solver->get_timings();
  const double cycles = dealii::Utilities::MPI::sum(solver->element_cycles(), comm);
  const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  const double       loop_max = dealii::Utilities::MPI::max(loop, comm);
  // ns per element-cycle per core: wall time x ranks / element-cycles.
  const auto per = [&](const double seconds) {
    return 1e9 * dealii::Utilities::MPI::max(seconds, comm) * ranks / cycles;
  };
  const double erosion = per(t.erosion), contact = per(t.contact), update = per(t.update),
               material = per(t.material), internal = per(t.internal_force) - material;
  const double total = 1e9 * loop_max * ranks / cycles;
  const auto         energy   = solver->energies();
  const unsigned int n_active = solver->n_active_elements();
  if (root)
    {
      std::cout << "Case '" << name << "': " << n_active << " active elements, "
                << solver->get_step() << " steps to t = " << solver->get_time() << " s, " << ranks
                << " rank(s), " << solver->n_eroded() << " eroded\n"
                << std::fixed << std::setprecision(1)
                << "  ns per element-cycle per core (wall x ranks / element-cycles):\n"
                << "    total                " << std::setw(8) << total << '\n'
                << "    internal force       " << std::setw(8) << internal << '\n'
                << "    constitutive update  " << std::setw(8) << material << '\n'
                << "    contact              " << std::setw(8) << contact << '\n'
                << "    erosion/redistribute " << std::setw(8) << erosion << '\n'
                << "    nodal update + comm  " << std::setw(8) << update << '\n'
                << "    output (1 VTU / 1000 steps) " << std::setw(8)
                << 1e9 * output * ranks / (cycles / solver->get_step() * 1000) << '\n'
                << "  wall time " << std::setprecision(2) << loop_max << " s, energy balance error "
                << std::setprecision(3) << 100 * energy.relative_error() << " %\n";
    }
  return 0;
}
