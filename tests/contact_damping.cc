// Contact damping of the penalty springs (doc/formulation.md, "Contact
// damping"): an elastic block 2 x 2 x 2 elements dropped at 1 m/s on a rigid
// slab with coincident nodes through 'two surface' contact, no gravity and
// no friction, 'Contact damping' ξ = 0, 0.1, 0.2 and 1. Reference: the
// block as a rigid mass M on the pairs' springs and dashpots, both passes
// of each coincident pair (K = Σ 2 k_i, C = Σ 2 c_i with k_i = s m_i / Δt²
// and c_i = min(2 ξ sqrt(k_i m_red,i), ½ m_red,i / Δt) from the solver's
// nodal masses), whose dashpot never pulls: its restitution, integrated
// here with 10⁵ steps per contact. (Per pair, ξ is a fraction of the
// pair's critical damping, as LS-DYNA's VDC; the block as a whole sees
// less, about ξ sqrt(M_bottom / M); and since the pair lets go when its
// force reaches zero, the linear oscillator's exp(-ξπ/sqrt(1-ξ²)) does not
// apply.) Checks: the block's rebound velocity over the impact velocity
// within 0.05 of the reference for ξ <= 0.2, less rebound with more
// damping up to ξ = 1, the balance within 10⁻³ with the dissipation booked
// as contact energy.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <cmath>
#include <map>

#include "contact_interfaces.h"
#include "elastic_material.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double v0 = 1, h = 0.05, gap = 1e-4;

  /** Restitution of ẍ = max(0, -x - 2 ξ ẋ) for x < 0 (unit frequency), entering at ẋ = -1. */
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
    double block_damping = 0; ///< C / (2 sqrt(K M)) of the rigid-block model
  };

  Result
  run(const double xi)
  {
    const auto interfaces = testing::contact_interfaces(R"(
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
    bodies[0].material = testing::linear_elastic(9.5e9, 0.3, 900);
    bodies[1].material = testing::rigid(900);
    bodies[0].boundary_conditions.initial_velocity = dealii::Tensor<1, 3>({0., 0., -v0});
    Solver::ElementSettings element;
    element.bulk_viscosity = false;
    Solver::TimeSettings time;
    time.end_time = 1;
    Solver::ExplicitSolver solver(MPI_COMM_WORLD, bodies, interfaces, element, time);
    solver.setup();
    Result       r;
    const double kinetic0 = solver.energies().kinetic;
    // The rigid-block model from the nodal masses: the block's bottom nodes
    // and the slab's coincident top nodes.
    {
      const auto &X = solver.get_reference_position();
      const auto &m = solver.get_mass();
      const double dt = solver.get_time_step(), s = 0.1;
      std::map<std::pair<long, long>, double> bottom, top;
      for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
        {
          const auto key = std::make_pair(std::lround(X.local_element(i) / h * 2),
                                          std::lround(X.local_element(i + 1) / h * 2));
          if (std::abs(X.local_element(i + 2) - gap) < 1e-9)
            bottom[key] = m.local_element(i);
          if (std::abs(X.local_element(i + 2)) < 1e-9)
            top[key] = m.local_element(i);
        }
      double K = 0, C = 0;
      for (const auto &[key, m_i] : bottom)
        {
          const double m_f = top.at(key), k = s * std::min(m_i, m_f) / (dt * dt);
          const double m_red = m_i * m_f / (m_i + m_f);
          K += 2 * k;
          C += 2 * std::min(2 * xi * std::sqrt(k * m_red), 0.5 * m_red / dt);
        }
      const double M  = solver.body_motions()[0].mass;
      r.block_damping = C / (2 * std::sqrt(K * M));
    }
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
  double previous = 2;
  for (const double xi : {0., 0.1, 0.2, 1.})
    {
      const Result      r         = run(xi);
      const double      reference = restitution(r.block_damping);
      const std::string what      = "damping " + fmt(xi, 2);
      // At ξ = 1 the cap on the dashpot and the block's own ringing, which
      // the rigid-block model lacks, leave more rebound than the model.
      if (xi <= 0.2)
        check(std::abs(r.restitution - reference) <= 0.05,
              what + ": restitution " + fmt(r.restitution, 2) + ", rigid block on the pairs (ξ " +
                fmt(r.block_damping, 2) + ") " + fmt(reference, 2) + " (within 0.05)");
      check(r.restitution < previous, what + ": less rebound than with less damping (" +
                                        fmt(r.restitution, 2) + ")");
      previous = r.restitution;
      check(std::abs(r.balance_error) <= 1e-3,
            what + ": energy balance within 1e-3 (" + fmt(r.balance_error, 1) + ")");
      check(std::abs(r.dissipated - r.kinetic_lost) <= 1e-3 * 0.5 * v0 * v0,
            what + ": the contact's booked energy is the mechanical energy lost");
    }
  return testing::finish();
}
