#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/collision/collision_run.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace IceImpact
{
  namespace Collision
  {
    using namespace dealii;

    namespace
    {
      std::string
      hms(const double seconds)
      {
        const long         s = std::lround(std::max(0., seconds));
        std::ostringstream out;
        out << std::setfill('0') << std::setw(2) << s / 3600 << ':' << std::setw(2) << (s / 60) % 60
            << ':' << std::setw(2) << s % 60;
        return out.str();
      }

      const char *history_header =
        "time,dt,penetration,force_x,force_y,force_z,normal_force,nominal_area,actual_area,"
        "nominal_pressure,actual_pressure,kinetic,elastic,plastic,contact,hourglass,"
        "bulk_viscosity,external_work,eroded_kinetic,eroded_internal,energy_error,"
        "eroded_elements,contact_nodes,added_mass";

      /** A name as a CSV column suffix: blanks become underscores. */
      std::string
      column_name(std::string name)
      {
        std::replace(name.begin(), name.end(), ' ', '_');
        return name;
      }

      /**
       * CSV columns of the contact interfaces (energy and contact nodes of
       * each) and of the components (internal, plastic, eroded energy).
       */
      /**
       * Resident memory of a run per element [bytes], rounded up from the
       * figures that bench/collision_benchmark measures (doc/benchmarks.md,
       * "Memory"): element arrays, DoF handler, p4est, contact surfaces,
       * summed over the ranks.
       */
      constexpr double bytes_per_element = 3000;

      /** MemAvailable of /proc/meminfo [bytes]; 0 if not known. */
      double
      available_memory()
      {
        std::ifstream in("/proc/meminfo");
        std::string   key, unit;
        double        kilobytes = 0;
        while (in >> key >> kilobytes >> unit)
          if (key == "MemAvailable:")
            return kilobytes * 1024;
        return 0;
      }

      std::string
      rounded(const double x)
      {
        std::ostringstream s;
        s << std::setprecision(2) << x;
        return s.str();
      }

      /**
       * Refuse a scenario whose meshes would not fit, before any is built
       * (a mesh of 1e10 elements takes hours to build and then exhausts
       * the memory): the estimate of each shape against 'Bodies/Maximum
       * elements', or if that is 0 against the memory available. Names the
       * entry of the largest body.
       */
      void
      check_mesh_size(const std::vector<BodyDescription> &bodies, const double maximum_elements)
      {
        double                                  total   = 0;
        const Geometry::Shape::ElementEstimate *largest = nullptr;
        for (const BodyDescription &body : bodies)
          {
            const auto &estimate = body.element_estimate();
            total += estimate.n_elements;
            if (largest == nullptr || estimate.n_elements > largest->n_elements)
              largest = &estimate;
          }
        if (largest == nullptr || largest->entry.empty())
          return;
        const double      gigabytes = total * bytes_per_element / 1e9;
        const std::string estimate  = "makes about " + rounded(total) +
                                     " elements (estimated before meshing), which need about " +
                                     rounded(gigabytes) + " GB of memory";
        if (maximum_elements > 0)
          {
            if (total > maximum_elements)
              throw InputError(largest->entry, "the scenario " + estimate + ", more than the " +
                                                 rounded(maximum_elements) +
                                                 " of 'Bodies/Maximum elements'");
            return;
          }
        const double available = available_memory();
        if (available > 0 && total * bytes_per_element > available)
          throw InputError(largest->entry,
                           "the scenario " + estimate + ", more than the " +
                             rounded(available / 1e9) +
                             " GB this machine has available: choose a larger element size "
                             "(or, on a cluster, set 'Bodies/Maximum elements')");
      }

      std::string
      extra_columns(const Solver::ExplicitSolver &solver)
      {
        std::string columns;
        for (const auto &interface : solver.get_contact_interfaces())
          {
            const std::string name = column_name(interface->name());
            columns += ",contact_energy:" + name + ",contact_nodes:" + name;
          }
        for (const auto &part : solver.get_parts())
          {
            const std::string name = column_name(part.name);
            columns += ",internal:" + name + ",plastic:" + name + ",eroded:" + name;
          }
        return columns;
      }
    } // namespace


    void
    HistorySettings::declare_parameters(ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Output");
      prm.declare_entry("Time history interval", "20", Patterns::Integer(1),
                        "Steps between rows of time_history.csv (columns in doc/running.md).");
      prm.declare_entry("VTU interval", "0", Patterns::Double(0),
                        "Simulated time [s] between VTU/PVTU snapshots for ParaView; 0: "
                        "first and last state only.");
      prm.declare_entry("Progress interval", "5", Patterns::Double(0),
                        "Wall-clock seconds between progress lines.");
      prm.declare_entry("Design curves", "ISO 19906 ALIE: 7.40, -0.70", Patterns::Anything(),
                        "Pressure-area design curves p = C A^e (p in MPa, A in m^2) drawn "
                        "on the pressure-area plot, 'name: C, e' separated by ';'. "
                        "Default: the ISO 19906 abnormal-level ice event curve of Masterson "
                        "et al. (2007), p = 7.40 A^-0.70, as commonly cited.");
      StructureResponse::declare_parameters(prm);
    }


    void
    HistorySettings::parse_parameters(ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Output");
      history_interval  = prm.get_integer("Time history interval");
      vtu_interval      = get_number(prm, "VTU interval");
      progress_interval = get_number(prm, "Progress interval");
      design_curves.clear();
      std::stringstream curves(prm.get("Design curves"));
      std::string       curve;
      while (std::getline(curves, curve, ';'))
        {
          if (curve.find_first_not_of(" \t") == std::string::npos)
            continue;
          const auto colon = curve.find(':');
          require(colon != std::string::npos, "Design curves",
                  "each curve is 'name: C, exponent', got '" + curve + "'");
          const auto values = parse_number_list(curve.substr(colon + 1), "Design curves");
          require(values.size() == 2 && values[0] > 0, "Design curves",
                  "each curve needs a positive C and an exponent, got '" + curve + "'");
          std::string name = curve.substr(0, colon);
          name.erase(0, name.find_first_not_of(" \t"));
          name.erase(name.find_last_not_of(" \t") + 1);
          design_curves.push_back({name, values[0], values[1]});
        }
    }


    void
    Run::declare_parameters(ParameterHandler &prm, const std::vector<std::string> &body_names)
    {
      declare_bodies(prm, body_names);
      Contact::declare_parameters(prm);
      Solver::ElementSettings::declare_parameters(prm);
      Solver::TimeSettings::declare_parameters(prm);
      HistorySettings::declare_parameters(prm);
    }


    void
    Run::parse_parameters(ParameterHandler &prm)
    {
      std::vector<std::string> names;
      {
        const ScopedSubsection scope(prm, "Bodies");
        names = Utilities::split_string_list(prm.get("Names"));
        bodies.clear();
        for (const std::string &name : names)
          {
            const ScopedSubsection body(prm, name);
            bodies.emplace_back();
            bodies.back().parse_parameters(prm, name);
          }
        check_mesh_size(bodies, get_number(prm, "Maximum elements"));
      }
      if (std::all_of(bodies.begin(), bodies.end(), [](const auto &b) { return b.is_rigid(); }))
        throw InputError("Bodies/" + names[0] + "/Material model",
                         "every body is rigid: the scenario needs a deformable body");
      contact_interfaces = Contact::create_interfaces(prm);
      element.parse_parameters(prm);
      time.parse_parameters(prm);
      output.parse_parameters(prm);
      history.parse_parameters(prm);
      {
        const ScopedSubsection scope(prm, "Output");
        response.parse_parameters(prm, names);
      }

      std::ostringstream text;
      prm.print_parameters(text, ParameterHandler::PRM);
      used_parameters = text.str();
    }


    std::unique_ptr<Solver::ExplicitSolver>
    Run::make_solver(const MPI_Comm communicator) const
    {
      std::vector<Solver::Body> solver_bodies;
      std::vector<std::string>  names;
      for (const BodyDescription &b : bodies)
        {
          solver_bodies.push_back(b.make_body());
          names.push_back(b.name());
        }

      // Each solver gets interfaces of its own (they keep state); parsing
      // them again from the stored parameters keeps make_solver() const.
      ParameterHandler prm;
      declare_parameters(prm, names);
      prm.parse_input_from_string(used_parameters, "", /*skip_undefined=*/true);
      std::vector<std::shared_ptr<Contact::Interface>> interfaces;
      for (auto &interface : Contact::create_interfaces(prm))
        interfaces.push_back(std::move(interface));
      auto solver = std::make_unique<Solver::ExplicitSolver>(
        communicator, std::move(solver_bodies), std::move(interfaces), element, time);
      solver->setup();
      return solver;
    }


    void
    Run::execute(std::ostream &out, const MPI_Comm communicator) const
    {
      const bool root = Utilities::MPI::this_mpi_process(communicator) == 0;
      const auto wall_start = std::chrono::steady_clock::now();
      const auto wall       = [&]() {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      };
      // Set up first: a scenario that cannot start leaves no output behind.
      auto solver = make_solver(communicator);
      response.check_reach(*solver, time.end_time);

      // Rank 0 checks and creates the folder; everybody learns the verdict.
      std::string error;
      if (root)
        try
          {
            prepare_output_directory(output);
          }
        catch (const InputError &e)
          {
            error = e.what();
          }
      error = Utilities::MPI::broadcast(communicator, error, 0);
      if (!error.empty())
        throw InputError("Output/Directory", error.substr(error.find(": ") + 2));

      const unsigned int n_elements = solver->n_active_elements();
      // Selective mass scaling of solid shells: reported, as LS-DYNA does.
      double       added_mass = solver->added_mass();
      const double shell_mass = solver->shell_mass();
      if (root)
        {
          out << "Collision: " << n_elements << " elements on "
              << Utilities::MPI::n_mpi_processes(communicator) << " rank(s), time step "
              << solver->get_time_step() << " s, end time " << time.end_time << " s\n";
          for (const BodyDescription &b : bodies)
            out << "  body '" << b.name() << "': " << b.summary() << '\n';
          if (shell_mass > 0)
            out << "  solid shells: mass " << shell_mass << " kg, selective mass scaling adds "
                << added_mass << " kg (" << 100 * added_mass / shell_mass
                << " % of it) to the thickness modes; translational mass unchanged\n";
          out << "  parts (VTU field 'part'):";
          for (unsigned int p = 0; p < solver->get_parts().size(); ++p)
            out << (p > 0 ? "," : "") << ' ' << p << " = " << solver->get_parts()[p].name;
          out << '\n';
        }

      std::ofstream csv;
      if (root)
        {
          // Every parameter the run used, defaults included: the run can be
          // repeated from its output folder alone.
          write_file_atomically(output.directory + "/parameters.prm", used_parameters);
          csv.open(output.directory + "/time_history.csv");
          csv << history_header << extra_columns(*solver)
              << (response.enabled() ? StructureResponse::header() : "") << '\n'
              << std::setprecision(9);
        }
      std::vector<std::pair<double, std::string>> snapshots;
      unsigned int                                 vtu_counter = 0;
      const auto write_snapshot = [&]() {
        const std::string name = solver->write_vtu(output.directory, "solution", vtu_counter++);
        snapshots.emplace_back(solver->get_time(), name);
        if (root)
          {
            std::ofstream pvd(output.directory + "/solution.pvd");
            DataOutBase::write_pvd_record(pvd, snapshots);
          }
      };

      double            peak_force = 0, max_penetration = 0;
      StructureResponse structure = response;
      const auto record = [&]() {
        const Solver::EnergyBalance e = solver->energies();
        added_mass                    = solver->added_mass(); // eroded elements take theirs
        const Solver::ContactReport c = solver->contact_report();
        const std::vector<double>   interface_energy = solver->interface_energies();
        const auto                  part_energy = solver->part_energies();
        std::vector<unsigned int>   interface_nodes;
        for (unsigned int k = 0; k < interface_energy.size(); ++k)
          interface_nodes.push_back(solver->interface_report(k).n_contact_nodes);
        StructureResponse::Values r;
        if (structure.enabled())
          r = structure.evaluate(*solver, std::any_of(interface_nodes.begin(), interface_nodes.end(),
                                                      [](const unsigned int n) { return n > 0; }));
        peak_force      = std::max(peak_force, c.normal_force);
        max_penetration = std::max(max_penetration, c.penetration);
        if (root)
          {
            const auto pressure = [&](const double area) { return area > 0 ? c.normal_force / area : 0.; };
            csv << solver->get_time() << ',' << solver->get_time_step() << ',' << c.penetration << ','
                << c.force[0] << ',' << c.force[1] << ',' << c.force[2] << ',' << c.normal_force << ','
                << c.nominal_area << ',' << c.actual_area << ',' << pressure(c.nominal_area) << ','
                << pressure(c.actual_area) << ',' << e.kinetic << ',' << e.elastic << ',' << e.plastic
                << ',' << e.contact << ',' << e.hourglass << ',' << e.bulk_viscosity << ','
                << e.external_work << ',' << e.eroded_kinetic << ',' << e.eroded_internal << ','
                << e.relative_error() << ',' << solver->n_eroded() << ',' << c.n_contact_nodes << ','
                << added_mass;
            for (unsigned int k = 0; k < interface_energy.size(); ++k)
              csv << ',' << interface_energy[k] << ',' << interface_nodes[k];
            for (const auto &p : part_energy)
              csv << ',' << p.internal << ',' << p.plastic << ',' << p.eroded;
            if (structure.enabled())
              csv << ',' << r.deformation << ',' << r.travel << ',' << r.penetration << ','
                  << r.ice_ratio;
            csv << std::endl; // flushed: a killed run keeps every finished row
          }
        return e;
      };

      record();
      write_snapshot();
      double next_vtu      = history.vtu_interval;
      double next_progress = history.progress_interval;
      try
        {
          while (!solver->finished())
            {
              solver->advance();
              if (solver->get_step() % history.history_interval == 0)
                record();
              if (history.vtu_interval > 0 && solver->get_time() >= next_vtu && !solver->finished())
                {
                  write_snapshot();
                  next_vtu += history.vtu_interval;
                }
              if (root && wall() >= next_progress)
                {
                  const double fraction = solver->get_time() / time.end_time;
                  out << "  t = " << std::scientific << std::setprecision(3) << solver->get_time()
                      << " s (" << std::fixed << std::setprecision(1) << 100 * fraction << " %), step "
                      << solver->get_step() << ", " << std::setprecision(0)
                      << solver->get_step() / wall() << " steps/s, ETA "
                      << hms(wall() * (1 - fraction) / std::max(fraction, 1e-12)) << std::endl;
                  out.unsetf(std::ios::floatfield);
                  out << std::setprecision(6);
                  next_progress += history.progress_interval;
                }
            }
        }
      catch (const Solver::InstabilityError &)
        {
          // Keep what is known: the time history so far and the state that
          // went wrong, for inspection in ParaView.
          write_snapshot();
          throw;
        }
      const Solver::EnergyBalance final_energy = record();
      write_snapshot();
      if (root && solver->whole_body_eroded())
        out << "Every deformable element has eroded at t = " << solver->get_time()
            << " s: the run ends before its end time.\n";

      const double       cycles  = Utilities::MPI::sum(solver->element_cycles(), communicator);
      const unsigned int tension = solver->n_failed_in_tension();
      if (root)
        {
          std::ofstream curves(output.directory + "/design_curves.csv");
          curves << "name,coefficient_MPa,exponent\n";
          for (const auto &c : history.design_curves)
            curves << c.name << ',' << c.coefficient << ',' << c.exponent << '\n';
          curves.close();

          const double seconds = wall();
          out << "Summary\n"
              << "  wall time            " << hms(seconds) << " (" << std::setprecision(4) << seconds
              << " s)\n"
              << "  steps                " << solver->get_step() << '\n'
              << "  element-cycles/s     " << std::setprecision(4) << cycles / seconds << " ("
              << 1e9 * seconds / cycles << " ns per element-cycle, all ranks)\n"
              << "  peak contact force   " << peak_force / 1e6 << " MN\n"
              << "  max penetration      " << max_penetration << " m\n"
              << "  eroded elements      " << solver->n_eroded() << " (" << tension
              << " by the tensile cut-off)\n"
              << "  energy balance error " << 100 * final_energy.relative_error() << " %\n"
              << "Results in " << output.directory << "/ (time_history.csv, solution.pvd)\n";
          if (output.plots &&
              run_plot_script("plot_collision.py", shell_quote(output.directory)))
            out << "Plots: " << output.directory << "/pressure_area.png, force_penetration.png, "
                << "energies.png\n";
        }
    }
  } // namespace Collision
} // namespace IceImpact
