// A contact interface as a plugin: a rigid sphere in prescribed motion, the
// simplest model of a ship's bulbous bow striking a growler
// (cookbooks/rigid_sphere_contact/doc.md). Built as a shared library of its
// own and loaded by the parameter file's 'Additional shared libraries'
// entry; no file of IceImpact changes.
#include <deal.II/base/mpi.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/utilities/input_error.h>

#include <limits>

namespace RigidSphere
{
  using namespace IceImpact;
  using namespace IceImpact::Contact;
  using dealii::Point;
  using dealii::Tensor;

  /**
   * Node-to-sphere penalty contact with Coulomb friction. A surface node at
   * x has the gap g = |x - c(t)| - R to the sphere of centre c(t) = c_0 + v t
   * and radius R; where g < 0 it is pushed out along n = (x - c) / |x - c|
   * by a spring k = s m / Δt² (the shared 'Penalty scale' s, the node's
   * mass m: LS-DYNA's SOFT = 1 stiffness, which never limits the step),
   * f_n = -k g n. The tangential force is an elastic-slip predictor on the
   * last step's force, k times the slip relative to the sphere, returned to
   * the Coulomb cone μ f_n (the shared 'Friction coefficient'). The work of
   * the forces is booked by the trapezoidal rule: what the bodies do on the
   * springs and in friction is the interface's energy, what the moving
   * sphere does on the bodies is external work.
   */
  class Interface : public Contact::Interface
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      const auto vector3 = dealii::Patterns::List(dealii::Patterns::Double(), 3, 3);
      prm.declare_entry("Center", "0, 0, -2", vector3, "Centre c_0 of the sphere at t = 0 [m].");
      prm.declare_entry("Radius", "1", dealii::Patterns::Double(), "Radius R of the sphere [m].");
      prm.declare_entry("Velocity", "0, 0, 2", vector3,
                        "Constant velocity v of the sphere [m/s] (prescribed motion).");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      const auto c = parse_number_list(prm.get("Center"), "Center");
      const auto v = parse_number_list(prm.get("Velocity"), "Velocity");
      radius       = get_number(prm, "Radius");
      require(radius > 0, "Radius", "must be positive");
      for (unsigned int d = 0; d < 3; ++d)
        {
          initial_center[d] = c[d];
          velocity[d]       = v[d];
        }
    }

    std::string
    name() const override
    {
      return "rigid sphere";
    }

    /** The sphere must start outside the bodies: the smallest gap at t = 0. */
    void
    setup(const SolverView &new_view, const bool initial) override
    {
      view = new_view;
      if (!initial)
        return;
      double gap = std::numeric_limits<double>::infinity();
      for (const unsigned int i : view.surface->owned_nodes)
        gap = std::min(gap, position(*view.reference_position, i).distance(initial_center) - radius);
      initial_gap = dealii::Utilities::MPI::min(gap, view.communicator);
      require(initial_gap >= -1e-9 * view.length_scale, "Contact/rigid sphere/Center",
              "the sphere starts inside a body (" + std::to_string(-initial_gap) +
                " m deep); place it outside");
    }

    ContactTotals
    compute_forces(const Step &step, NodalHistory &history, VectorType &force) override
    {
      ContactTotals  totals;
      const double   dt     = step.time_step;
      const Point<3> center = initial_center + step.time * velocity;
      for (const unsigned int i : view.surface->owned_nodes)
        {
          Tensor<1, 3> old_force, slip, new_force;
          Point<3>     x;
          for (unsigned int c = 0; c < 3; ++c)
            {
              old_force[c] = history.force.local_element(i + c);
              x[c] = view.reference_position->local_element(i + c) + view.displacement->local_element(i + c);
              slip[c] = (view.velocity->local_element(i + c) - velocity[c]) * dt;
            }
          const Tensor<1, 3> r = x - center;
          const double       g = r.norm() - radius;
          if (g < 0 && r.norm() > 0)
            {
              const Tensor<1, 3> n  = r / r.norm();
              const double       k  = settings.penalty_scale * view.mass->local_element(i) / (dt * dt);
              const double       fn = -k * g;
              Tensor<1, 3>       ft = old_force - (old_force * n) * n - k * (slip - (slip * n) * n);
              const double       limit = settings.friction_coefficient * fn;
              if (ft.norm() > limit)
                ft *= limit / ft.norm();
              new_force = fn * n + ft;
              ++totals.n_contact_nodes;
            }
          if (old_force.norm_square() == 0 && new_force.norm_square() == 0)
            continue;
          const Tensor<1, 3> mean = 0.5 * (old_force + new_force);
          totals.contact_work -= mean * slip;
          totals.plate_work += mean * (dt * velocity);
          totals.force += new_force;
          for (unsigned int c = 0; c < 3; ++c)
            {
              history.force.local_element(i + c) = new_force[c];
              force.local_element(i + c) += new_force[c];
            }
        }
      return totals;
    }

    /** The sphere's force is the load; the struck body is everything it touches. */
    bool
    reports_load() const override
    {
      return true;
    }

    /**
     * Force on the bodies, its component along the motion, and the
     * penetration: the sphere's travel since it first touched, less the
     * springs' mean compression Σ m (-g) / Σ m over the nodes in contact
     * (as the rigid plate reports it). No contact areas: 0 in the CSV.
     */
    ContactReport
    report(const double time, const NodalHistory &history, const bool /*with_areas*/) const override
    {
      ContactReport  report = sum_nodal_forces(view.communicator, view.surface->owned_nodes, history.force);
      const double   speed  = velocity.norm();
      const Point<3> center = initial_center + time * velocity;
      report.normal_force   = speed > 0 ? report.force * velocity / speed : 0.;
      double moments[2]     = {0, 0}; // Σ m (-g), Σ m
      for (const unsigned int i : view.surface->owned_nodes)
        {
          Point<3> x = position(*view.reference_position, i);
          for (unsigned int c = 0; c < 3; ++c)
            x[c] += view.displacement->local_element(i + c);
          const double g = x.distance(center) - radius;
          if (g < 0)
            {
              moments[0] -= view.mass->local_element(i) * g;
              moments[1] += view.mass->local_element(i);
            }
        }
      dealii::Utilities::MPI::sum(moments, view.communicator, moments);
      const double advance = time * speed - time * (view.body_velocity * velocity) / (speed > 0 ? speed : 1) -
                             initial_gap;
      report.spring_compression = moments[1] > 0 ? moments[0] / moments[1] : 0.;
      report.penetration        = std::max(0., advance - report.spring_compression);
      return report;
    }

    void
    save_state(std::vector<double> &global, std::vector<double> &) const override
    {
      global = {initial_gap};
    }

    void
    load_state(const std::vector<double> &global, const std::vector<double> &) override
    {
      AssertThrow(global.size() == 1, dealii::ExcMessage("the checkpoint holds no rigid sphere state"));
      initial_gap = global[0];
    }

  private:
    static Point<3>
    position(const VectorType &X, const unsigned int i)
    {
      return Point<3>(X.local_element(i), X.local_element(i + 1), X.local_element(i + 2));
    }

    Point<3>     initial_center;
    Tensor<1, 3> velocity;
    double       radius      = 1;
    double       initial_gap = 0;
  };
} // namespace RigidSphere

ICE_IMPACT_REGISTER_CONTACT_INTERFACE(RigidSphere::Interface, "rigid sphere",
                                      "a rigid sphere in prescribed motion, penalty contact "
                                      "with friction (plugin, cookbooks/rigid_sphere_contact); "
                                      "parameters in 'Contact/rigid sphere'.")
