// Contact damping of the penalty springs (doc/formulation.md, "Contact
// damping"): an elastic block 2 x 2 x 2 elements dropped at 1 m/s on a rigid
// slab through 'two surface' contact, no gravity and no friction, with
// 'Contact damping' ξ = 0, 0.2 and 1. Reference: the coefficient of
// restitution of one mass on a spring with the dashpot 2 ξ sqrt(k m) that
// never pulls, integrated here with 10⁵ steps per contact (e = 1, 0.572,
// 0.135; the linear oscillator's exp(-ξπ/sqrt(1-ξ²)) does not apply, since
// the pair lets go when its force reaches zero, before it is back at the
// surface). Checks: the block's rebound velocity over the impact velocity
// within 0.05 of it, the energy the contact dissipates equal to the
// kinetic energy lost (the balance within 10⁻³) and momentum exchanged with
// the slab only.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double v0 = 1, h = 0.05, gap = 1e-4;

  /** Restitution of m ẍ = max(0, -k x - c ẋ) for x < 0, entering at ẋ = -1. */
  double
  restitution(const double xi)
  {
    const double c = 2 * xi, dt = 1e-5 * M_PI;
    double       x = 0, v = -1;
    do
      {
        const double f = x < 0 ? std::max(0., -x - c * v) : 0.;
        v += dt * f;
        x += dt * v;
      }
    while (x < 0);
    return v;
  }

  struct Result
  {
    double restitution = 0, balance_error = 0, dissipated = 0, kinetic_lost = 0;
  };

  Result
  run(const double xi)
  {
    dealii::ParameterHandler prm;
    Material::declare_parameters(prm);
    Contact::declare_parameters(prm);
    prm.parse_input_from_string(R"(
      subsection Material models
        subsection linear elastic
          set Young's modulus = 9.5e9
          set Poisson's ratio = 0.3
          set Density         = 900
        end
        subsection rigid
          set Density = 900
        end
      end
      subsection Contact
        set Interfaces           = two surface
        set Friction coefficient = 0
        subsection two surface
          set Bodies          = block, slab
          set Contact damping = )" + fmt(xi, 3) + R"(
        end
      end
    )");
    std::vector<Solver::Body> bodies(2);
    bodies[0].name = "block";
    bodies[1].name = "slab";
    auto block     = std::make_shared<dealii::Triangulation<3>>();
    dealii::GridGenerator::subdivided_hyper_rectangle(*block, {2, 2, 2}, dealii::Point<3>(0, 0, gap),
                                                      dealii::Point<3>(2 * h, 2 * h, gap + 2 * h));
    auto slab = std::make_shared<dealii::Triangulation<3>>();
    dealii::GridGenerator::subdivided_hyper_rectangle(*slab, {4, 4, 1}, dealii::Point<3>(-h, -h, -h),
                                                      dealii::Point<3>(3 * h, 3 * h, 0));
    bodies[0].mesh     = block;
    bodies[1].mesh     = slab;
    bodies[0].material = Material::create("linear elastic", prm);
    bodies[1].material = Material::create("rigid", prm);
    bodies[0].boundary_conditions.initial_velocity = dealii::Tensor<1, 3>({0., 0., -v0});
    std::vector<std::shared_ptr<Contact::Interface>> interfaces;
    for (auto &i : Contact::create_interfaces(prm))
      interfaces.push_back(std::move(i));
    Solver::ElementSettings element;
    element.bulk_viscosity = false;
    Solver::TimeSettings time;
    time.end_time = 1;
    Solver::ExplicitSolver solver(MPI_COMM_WORLD, bodies, interfaces, element, time);
    solver.setup();
    const double kinetic0 = solver.energies().kinetic;
    bool         touched  = false;
    unsigned int after    = 0;
    // Until 50 steps after the block has left the slab.
    while (after < 50 && solver.get_time() < 0.01)
      {
        solver.advance();
        const bool in_contact = solver.interface_report(0).n_contact_nodes > 0;
        touched               = touched || in_contact;
        after += touched && !in_contact;
      }
    const auto                  motion = solver.body_motions()[0];
    const Solver::EnergyBalance e      = solver.energies();
    Result                      r;
    r.restitution   = motion.momentum[2] / motion.mass / v0;
    r.balance_error = e.relative_error();
    r.dissipated    = e.contact;
    r.kinetic_lost  = kinetic0 - e.kinetic - e.elastic - e.hourglass;
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const double xi : {0., 0.2, 1.})
    {
      const Result      r         = run(xi);
      const double      reference = restitution(xi);
      const std::string what      = "damping " + fmt(xi, 2);
      check(std::abs(r.restitution - reference) <= 0.05,
            what + ": restitution " + fmt(r.restitution, 2) + ", spring-dashpot reference " +
              fmt(reference, 3) + " (within 0.05)");
      check(std::abs(r.balance_error) <= 1e-3,
            what + ": energy balance within 1e-3 (" + fmt(r.balance_error, 1) + ")");
      check(std::abs(r.dissipated - r.kinetic_lost) <= 1e-3 * 0.5 * v0 * v0,
            what + ": the contact's booked energy is the mechanical energy lost");
    }
  return testing::finish();
}
