#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/collision/collision_run.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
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
      /**
       * Resident memory of a run per element [bytes], rounded up from the
       * figures that bench/collision_benchmark measures (doc/benchmarks.md,
       * "Memory"): element arrays, DoF handler, triangulation, contact surfaces,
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
      ProbeSettings::declare_parameters(prm);
      VtuSeries::declare_parameters(prm);
      Postprocess::declare_parameters(prm);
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
      Solver::CheckpointSettings::declare_parameters(prm);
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
      checkpoint.parse_parameters(prm);
      {
        const ScopedSubsection scope(prm, "Output");
        Postprocess::create_postprocessors(prm, names); // checked here, created for each run
        probes.parse_parameters(prm, names);
        std::vector<std::string> history_names;
        for (const BodyDescription &b : bodies)
          for (const std::string &name : b.material_model().history_names())
            history_names.push_back(name);
        vtu_series = VtuSeries::parse_parameters(prm, history.vtu_interval, names, history_names);
      }

      std::ostringstream text;
      prm.print_parameters(text, ParameterHandler::PRM);
      used_parameters = text.str();
    }


    std::unique_ptr<Solver::ExplicitSolver>
    Run::create_solver(const MPI_Comm communicator) const
    {
      std::vector<Solver::Body> solver_bodies;
      for (unsigned int b = 0; b < bodies.size(); ++b)
        {
          solver_bodies.push_back(bodies[b].make_body(element));
          solver_bodies.back().probes = probes.probes[b];
        }

      // Each solver gets interfaces of its own (they keep state); parsing
      // them again from the stored parameters keeps create_solver() const.
      ParameterHandler prm;
      reparse(prm);
      std::vector<std::shared_ptr<Contact::Interface>> interfaces;
      for (auto &interface : Contact::create_interfaces(prm))
        interfaces.push_back(std::move(interface));
      return std::make_unique<Solver::ExplicitSolver>(communicator, std::move(solver_bodies),
                                                      std::move(interfaces), element, time);
    }


    std::vector<std::string>
    Run::body_names() const
    {
      std::vector<std::string> names;
      for (const BodyDescription &b : bodies)
        names.push_back(b.name());
      return names;
    }


    void
    Run::reparse(ParameterHandler &prm) const
    {
      declare_parameters(prm, body_names());
      prm.parse_input_from_string(used_parameters, "", /*skip_undefined=*/true);
    }


    std::vector<Postprocess::Listed>
    Run::create_postprocessors() const
    {
      ParameterHandler prm;
      reparse(prm);
      const ScopedSubsection scope(prm, "Output");
      return Postprocess::create_postprocessors(prm, body_names());
    }


    std::unique_ptr<Solver::ExplicitSolver>
    Run::make_solver(const MPI_Comm communicator) const
    {
      auto solver = create_solver(communicator);
      solver->setup();
      return solver;
    }


  } // namespace Collision
} // namespace IceImpact
