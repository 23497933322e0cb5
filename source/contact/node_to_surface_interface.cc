// The node-to-surface engine's entries (NodeToSurfaceSettings) and the
// interface plugins' shared part (NodeToSurfaceInterface), which hand the
// solver's view to the engine (node_to_surface.cc).

#include <deal.II/base/mpi.h>

#include <ice_impact/contact/node_to_surface.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>

namespace IceImpact
{
  namespace Contact
  {
    using namespace dealii;


    void
    NodeToSurfaceSettings::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Search margin", "0.5", Patterns::Double(),
                        "Candidate pairs are those closer than this fraction of the "
                        "smallest surface face; the bucket search is re-run whenever a "
                        "surface node has moved by half of it since the last search, so no "
                        "contact is missed between searches. In (0, 2].");
      prm.declare_entry("Maximum penetration", "0.5", Patterns::Double(),
                        "A node deeper behind a face than this fraction of the face size "
                        "is not in contact with it (it has passed through, or the face "
                        "lies across the body; LS-DYNA's penetration check). In (0, 1].");
      prm.declare_entry("Method", "penalty", Patterns::Selection("penalty|kinematic"),
                        "'penalty': springs k = s m / dt^2 with 'Contact/Penalty scale' s "
                        "(LS-DYNA SOFT=1). 'kinematic': the velocities of the nodes and faces "
                        "in contact are corrected so that no node will be behind a face after "
                        "the next step (LS-DYNA's constraint contact): no compliance, a clean "
                        "release, and only dissipation, no stored energy "
                        "(doc/formulation.md, 'Kinematic node-to-surface contact').");
      prm.declare_entry("Penalty release", "elastic", Patterns::Selection("elastic|no push"),
                        "'elastic': the penalty springs push until their compression is "
                        "gone and give back the energy they stored, which throws parting "
                        "bodies apart. 'no push': a pair's force never exceeds the force "
                        "that stops its approach within the step, so that bodies part "
                        "with the velocities their own stresses give them; what the "
                        "springs stored is booked as dissipation (doc/formulation.md, "
                        "'Penalty release'). Penalty method only.");
    }


    void
    NodeToSurfaceSettings::parse_parameters(ParameterHandler &prm)
    {
      margin_factor          = get_number(prm, "Search margin");
      max_penetration_factor = get_number(prm, "Maximum penetration");
      kinematic              = prm.get("Method") == "kinematic";
      release_without_push   = prm.get("Penalty release") == "no push";
      require(margin_factor > 0 && margin_factor <= 2, "Search margin", "must lie in (0, 2]");
      require(max_penetration_factor > 0 && max_penetration_factor <= 1, "Maximum penetration",
              "must lie in (0, 1]");
    }


    void
    NodeToSurfaceInterface::setup(const SolverView &new_view, const bool initial)
    {
      view = new_view;
      if (initial || !engine.has_pairing()) // not initial on resume
        engine.set_pairing(pairing_rule(view));
      engine.setup(view, settings, initial);
      if (initial && engine.initial_penetration() < -1e-6 * view.length_scale)
        report_overlap(-engine.initial_penetration());
    }


    unsigned int
    NodeToSurfaceInterface::body_index(const SolverView &  view,
                                       const std::string &name,
                                       const std::string &parameter)
    {
      const auto &names = view.body_names;
      const auto  found = std::find(names.begin(), names.end(), name);
      if (found == names.end())
        {
          std::string known;
          for (const auto &n : names)
            known += (known.empty() ? "'" : ", '") + n + "'";
          throw InputError(parameter, "unknown body '" + name + "'; the bodies are " + known);
        }
      return found - names.begin();
    }


    ContactTotals
    NodeToSurfaceInterface::compute_forces(const Step &step, NodalHistory &history, VectorType &force)
    {
      return engine.compute_forces(step, history, force);
    }


    double
    NodeToSurfaceInterface::friction_dissipation() const
    {
      return Utilities::MPI::sum(engine.friction_dissipation(), view.communicator);
    }


    ContactReport
    NodeToSurfaceInterface::report(const double time, const NodalHistory &history, const bool with_areas) const
    {
      ContactReport report      = Interface::report(time, history, with_areas);
      report.spring_compression = engine.spring_compression(history.state);
      return report;
    }
  } // namespace Contact
} // namespace IceImpact
