// Cost of the explicit loop in ns per element-cycle, total and split into
// internal force (element kinematics, hourglass, forces), constitutive update,
// contact, erosion/redistribution, nodal update, communication (ghost
// exchange) and output; and the resident memory per element (VmRSS and
// VmHWM of /proc/self/status, summed over the ranks) with the share of the
// solver's main structures. Cases:
//
//   block   the peer case "ice block crush": 32 x 32 x 32 hexahedra of 0.05 m
//           (a 1.6 m cube) of Table 1 ice at -1 C, bottom fixed, top driven
//           down at 2 m/s for 0.024 s (about 2 200 steps), with the paper's
//           local failure criterion (the element loop alone)
//   block:N the same block with N x N x N elements of 0.05 m (memory per
//           element of a large mesh, where the libraries' fixed memory no
//           longer counts)
//   sphere  the paper's 50 mm spherical iceberg struck by the rigid plate at
//           2 m/s, for a fixed number of steps (default 500), with the
//           default, non-local failure criterion
//   sphere-self  the same with the eroding self-contact of the ice (the
//           paper's contact set-up, Contact/Interfaces = rigid plate, single
//           surface)
//
// 'scalar' after the steps runs the one-point hexahedra one at a time
// (Element/Vectorized kernel = false), the reference of the vectorised kernel;
// 'assumed-strain' runs them with Element/Hourglass control = assumed strain;
// 'tangent-hourglass' with Element/Hourglass modulus = tangent;
// 'fully-integrated' runs the ice as fully integrated hexahedra (Element
// technology = fully integrated hexahedron, 8 Gauss points, mean dilatation);
// 'local' runs the ice with the paper's local failure criterion
// (Failure/Nonlocal length = 0) instead of the default non-local one
// (0.1 m, both tests averaged; doc/ice_model.md), the A/B of its cost.
//
//   cmake --build build --target collision-benchmark
//   mpirun -n N build/bench/collision-benchmark block|block:N|sphere|sphere-self [steps]
//       [scalar|assumed-strain|tangent-hourglass|fully-integrated|local]

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/solver/vtu_output.h>

#include <deal.II/distributed/tria.h>

#include <chrono>
#include <filesystem>
#include <fstream>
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

  // The paper's local failure criterion, for the A/B of the non-local one.
  const char *local_failure = R"(
    subsection Bodies
      subsection iceberg
        subsection Material models
          subsection tsai-wu ice
            subsection Failure
              set Nonlocal length = 0
            end
          end
        end
      end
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
  /** Field @p key ("VmRSS", "VmHWM") of /proc/self/status [bytes]. */
  double
  status_bytes(const std::string &key)
  {
    std::ifstream in("/proc/self/status");
    std::string   name, unit;
    double        kilobytes = 0;
    while (in >> name)
      {
        if (name == key + ":" && in >> kilobytes >> unit)
          return kilobytes * 1024;
        std::getline(in, unit);
      }
    return 0;
  }

  /** Bytes held by a vector (its capacity). */
  template <typename T>
  double
  bytes(const std::vector<T> &v)
  {
    return static_cast<double>(v.capacity() * sizeof(T));
  }

} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool        root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  const std::string name = argc > 1 ? argv[1] : "block";
  const std::string variant = argc > 3 ? argv[3] : "";
  const bool        scalar  = variant == "scalar";
  const bool        assumed_strain = variant == "assumed-strain";
  const bool        local          = variant == "local";
  const bool        tangent        = variant == "tangent-hourglass";
  const bool        fully_integrated = variant == "fully-integrated";
  const bool        block  = name == "block" || name.rfind("block:", 0) == 0;
  const int         block_cells = name.rfind("block:", 0) == 0 ? std::atoi(name.c_str() + 6) : 32;
  if ((!block && name != "sphere" && name != "sphere-self") || block_cells < 1 ||
      (argc > 3 && !scalar && !assumed_strain && !tangent && !fully_integrated && !local) || argc > 4)
    {
      if (root)
        std::cerr << "usage: collision-benchmark block|block:N|sphere|sphere-self [steps] "
                     "[scalar|assumed-strain|tangent-hourglass|fully-integrated|local]\n";
      return 2;
    }
  const unsigned int max_steps =
    argc > 2 && std::atoi(argv[2]) > 0 ? std::atoi(argv[2]) : (block ? 1000000 : 500);

  const double baseline_rss = dealii::Utilities::MPI::sum(status_bytes("VmRSS"), comm);

  dealii::ParameterHandler prm;
  declare_parameters(prm);
  prm.parse_input_from_string(block ? block_case : sphere_case);
  if (block_cells != 32)
    {
      const double edge = 0.05 * block_cells;
      prm.enter_subsection("Bodies");
      prm.enter_subsection("iceberg");
      prm.enter_subsection("Shapes");
      prm.enter_subsection("block");
      prm.set("Size", std::to_string(edge) + ", " + std::to_string(edge) + ", " + std::to_string(edge));
      prm.leave_subsection();
      prm.leave_subsection();
      prm.enter_subsection("Boundary conditions");
      prm.set("Driven nodes", "plane z " + std::to_string(edge));
      prm.leave_subsection();
      prm.leave_subsection();
      prm.leave_subsection();
    }
  if (fully_integrated)
    {
      prm.enter_subsection("Bodies");
      prm.enter_subsection("iceberg");
      prm.set("Element technology", "fully integrated hexahedron");
      prm.leave_subsection();
      prm.leave_subsection();
    }
  if (name == "sphere-self")
    {
      prm.enter_subsection("Contact");
      prm.set("Interfaces", "rigid plate, single surface");
      prm.leave_subsection();
    }
  if (scalar || assumed_strain || tangent)
    {
      prm.enter_subsection("Element");
      if (scalar)
        prm.set("Vectorized kernel", false);
      else if (assumed_strain)
        prm.set("Hourglass control", "assumed strain");
      else
        prm.set("Hourglass modulus", "tangent");
      prm.leave_subsection();
    }
  // The block measures the element loop without the non-local average
  // (which would take 8 passes a step on its 0.05 m elements): the figures
  // of doc/benchmarks.md compare element technologies and partitions.
  if (block || local)
    prm.parse_input_from_string(local_failure);
  Collision::Run run;
  run.parse_parameters(prm);

  auto         solver    = run.make_solver(comm);
  const double setup_rss = dealii::Utilities::MPI::sum(status_bytes("VmRSS"), comm);
  const double elements  = solver->n_active_elements();
  const auto   start     = std::chrono::steady_clock::now();
  while (!solver->finished() && solver->get_step() < max_steps)
    solver->advance();
  const double loop =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double loop_rss = dealii::Utilities::MPI::sum(status_bytes("VmRSS"), comm);

  // One VTU snapshot, timed separately (output cost per element-cycle of a
  // run writing every 1000 steps).
  const std::string dir = "collision_benchmark_output";
  if (root)
    std::filesystem::create_directories(dir);
  MPI_Barrier(comm);
  const auto out_start = std::chrono::steady_clock::now();
  Solver::write_vtu(*solver, dir, "benchmark", 0);
  const double output =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - out_start).count();

  // Memory, summed over the ranks: the process as the kernel sees it, and
  // what the main structures hold (deal.II's memory_consumption(), vector
  // capacities).
  const auto   sum       = [&](const double x) { return dealii::Utilities::MPI::sum(x, comm); };
  const double end_rss   = sum(status_bytes("VmRSS"));
  const double peak_rss  = sum(status_bytes("VmHWM"));
  const auto & dofs      = solver->get_dof_handler();
  const double tria_b    = sum(dofs.get_triangulation().memory_consumption());
  const double dof_b     = sum(dofs.memory_consumption());
  const double element_b = sum(static_cast<double>(solver->get_elements().memory_consumption()) +
                               bytes(solver->get_element_cells()));
  const double nodal_b   = sum(6 * solver->get_velocity().memory_consumption());

  const auto & t      = solver->get_timings();
  const double cycles = dealii::Utilities::MPI::sum(solver->element_cycles(), comm);
  const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
  const double       loop_max = dealii::Utilities::MPI::max(loop, comm);
  // ns per element-cycle per core: wall time x ranks / element-cycles.
  const auto per = [&](const double seconds) {
    return 1e9 * dealii::Utilities::MPI::max(seconds, comm) * ranks / cycles;
  };
  const double erosion = per(t.erosion), contact = per(t.contact), update = per(t.update),
               material = per(t.material), internal = per(t.internal_force) - material,
               communication = per(t.communication);
  const double total = 1e9 * loop_max * ranks / cycles;
  const auto         energy   = solver->energies();
  const unsigned int n_active = solver->n_active_elements();
  if (root)
    {
      std::cout << "Case '" << name << "': " << n_active << " active elements, "
                << solver->get_step() << " steps to t = " << solver->get_time() << " s, " << ranks
                << " rank(s), " << solver->n_eroded() << " eroded, "
                << (scalar ? "scalar kernel" : "vectorised kernel")
                << (assumed_strain ? ", assumed-strain hourglass control" : "")
                << (tangent ? ", tangent hourglass modulus" : "")
                << (local ? ", local failure criterion" : "") << '\n'
                << std::fixed << std::setprecision(1)
                << "  ns per element-cycle per core (wall x ranks / element-cycles):\n"
                << "    total                " << std::setw(8) << total << '\n'
                << "    internal force       " << std::setw(8) << internal << '\n'
                << "    constitutive update  " << std::setw(8) << material << '\n'
                << "    contact              " << std::setw(8) << contact << '\n'
                << "    erosion/redistribute " << std::setw(8) << erosion << '\n'
                << "    nodal update         " << std::setw(8) << update << '\n'
                << "    communication        " << std::setw(8) << communication << '\n'
                << "    output (1 VTU / 1000 steps) " << std::setw(8)
                << 1e9 * output * ranks / (cycles / solver->get_step() * 1000) << '\n'
                << "  wall time " << std::setprecision(2) << loop_max << " s, energy balance error "
                << std::setprecision(3) << 100 * energy.relative_error() << " %\n";
      // Bytes per element of the initial mesh, all ranks together.
      const auto kb = [&](const double b) { return b / elements / 1024; };
      std::cout << std::setprecision(2)
                << "  resident memory per element [KB], all ranks (" << elements
                << " elements):\n"
                << "    after setup (VmRSS)          " << std::setw(8) << kb(setup_rss) << '\n'
                << "    after the loop (VmRSS)       " << std::setw(8) << kb(loop_rss) << '\n'
                << "    after the VTU output (VmRSS) " << std::setw(8) << kb(end_rss) << '\n'
                << "    peak (VmHWM)                 " << std::setw(8) << kb(peak_rss) << '\n'
                << "    before setup (libraries, MPI)" << std::setw(8) << kb(baseline_rss) << '\n'
                << "    of it: triangulation         " << std::setw(8) << kb(tria_b) << '\n'
                << "           DoF handler (hp)      " << std::setw(8) << kb(dof_b) << '\n'
                << "           element arrays        " << std::setw(8) << kb(element_b) << '\n'
                << "           6 nodal vectors       " << std::setw(8) << kb(nodal_b) << '\n';
    }
  return 0;
}
