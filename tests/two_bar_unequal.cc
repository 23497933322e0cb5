// Head-on impact of a short bar on a long one at rest (doc/formulation.md,
// "Kinematic node-to-surface contact"), two elements across (h = 50 mm),
// through 'two surface' contact, and again through 'single surface'
// contact (the same engine, another pairing rule); and the short bar alone
// on the rigid plate. One-dimensional wave theory (ν = 0, equal material
// and section): contact lasts 2 L_s / c, after which the short bar is at
// rest and the long one carries the momentum, v_l = v0 L_s / L_l; on the
// rigid plate the short bar leaves at -v0 after the same time, under the
// force ρ c A v0 (within 5 % and 10 % there: the kinematic plate stops the
// bar's end layer of nodes inelastically, see below).
// Checks, for the kinematic method with bulk viscosity on and off: contact
// duration (at half force) within 2 % of 2 L_s / c and the force within 2 %
// of ½ ρ c A v0 (ρ c A v0 on the plate), bar velocities within 5 % of v0
// of the theory, momentum exact between the bars, energy balance within
// 0.5 %, and the account's error equal to an independent one -- the
// scheme's kinetic energy from the nodal velocities plus the strain energy
// of the element stresses -- within 0.1 % of the impact energy; for the
// penalty method (the default) the same energy checks, no energy created
// by the contact and at most 3 % kept by it between the bars; with its
// 'Penalty release = no push' the contact time within 2 % and the bar
// velocities within 5 % of v0 of the theory (the elastic springs throw the
// short bar back at -0.14 m/s and touch 19 % longer), at most 25 % of the
// impact energy kept by the contact; and bars
// twice as long at ν = 0.3 through the penalty contact: velocities within
// 10 % of v0 of the theory, the contact time within 10 %. On 2 ranks the contact face is the partition boundary;
// reference there: the serial run.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <cmath>

#include "contact_interfaces.h"
#include "elastic_material.h"
#include "serial_reference.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double L_s = 0.5, L_l = 1, a = 0.1, h = 0.05, gap = 1e-4, v0 = 1;
  constexpr double E = 9.5e9, rho = 900;

  struct Result
  {
    std::vector<double> time, force; ///< on the long bar (x)
    double plateau = 0; ///< mean force over the middle of the pulse
    double v_short = 0, v_long = 0, momentum0 = 0, momentum = 0;
    double contact_start = -1, contact_end = -1;
    double balance_error = 0, independent_error = 0, contact_energy = 0, kinetic0 = 0;
  };

  Result
  run(const MPI_Comm communicator, const std::string &interface, const std::string &method,
      const bool bulk_viscosity, const double nu = 0, const double scale = 1)
  {
    const bool plate = interface == "rigid plate";
    // "penalty (no push)": the penalty method with 'Penalty release = no push'.
    const bool        no_push = method == "penalty (no push)";
    const std::string entries = "set Method = " + std::string(no_push ? "penalty" : method) +
                                (no_push ? "\n set Penalty release = no push" : "") + "\n";
    const auto interfaces = testing::contact_interfaces(R"(
      subsection Contact
        set Interfaces = )" + interface + R"(
        set Friction coefficient = 0
        subsection two surface
          set Bodies = short, long
          )" + entries + R"(
        end
        subsection single surface
          )" + entries + R"(
        end
        subsection rigid plate
          # Where the long bar's end would be, facing the short bar.
          set Point = )" + std::to_string(scale * L_s + gap) + R"(, 0, 0
          set Normal = -1, 0, 0
          set Velocity = 0, 0, 0
          set Method = )" + (no_push ? std::string("penalty") : method) + R"(
        end
      end
    )");
    std::vector<Solver::Body> bodies(plate ? 1 : 2);
    const double              x0[2] = {0, scale * L_s + gap}, length[2] = {scale * L_s, scale * L_l};
    for (unsigned int k = 0; k < bodies.size(); ++k)
      {
        bodies[k].name = k == 0 ? "short" : "long";
        auto mesh      = std::make_shared<dealii::Triangulation<3>>();
        dealii::GridGenerator::subdivided_hyper_rectangle(
          *mesh, {static_cast<unsigned int>(std::lround(length[k] / h)), 2, 2},
          dealii::Point<3>(x0[k], 0, 0), dealii::Point<3>(x0[k] + length[k], a, a));
        bodies[k].mesh     = mesh;
        bodies[k].material = testing::linear_elastic(E, nu, rho);
      }
    bodies[0].boundary_conditions.initial_velocity = dealii::Tensor<1, 3>({v0, 0., 0.});
    Solver::ElementSettings element;
    element.bulk_viscosity = bulk_viscosity;
    Solver::TimeSettings time;
    const double         c = std::sqrt(E / rho);
    time.end_time          = gap / v0 + 3 * scale * L_s / c;
    Solver::ExplicitSolver solver(communicator, bodies, interfaces, element, time);
    solver.setup();

    Result r;
    r.kinetic0  = solver.energies().kinetic;
    r.momentum0 = solver.body_motions()[0].momentum[0];
    Solver::VectorType previous_velocity;
    while (!solver.finished())
      {
        previous_velocity = solver.get_velocity();
        solver.advance();
        const auto &X     = solver.get_reference_position();
        const auto &f     = solver.get_interface_force(0);
        // On the long bar (or the plate): the opposite of the short bar's.
        double      force = 0;
        for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
          if (X.local_element(i) < scale * L_s + gap / 2)
            force -= f.local_element(i);
        force = dealii::Utilities::MPI::sum(force, communicator);
        r.force.push_back(force);
        r.time.push_back(solver.get_time());
      }
    // Contact duration: the width of the force pulse at half its plateau,
    // ½ ρ c A v0 (the impedance formula), between the linearly
    // interpolated crossings -- the mesh smears the pulse's fronts over a
    // few steps each.
    const double plateau = (plate ? 1 : 0.5) * rho * std::sqrt(E / rho) * a * a * v0;
    for (unsigned int k = 1; k < r.force.size(); ++k)
      {
        const double f0 = r.force[k - 1] - plateau / 2, f1 = r.force[k] - plateau / 2;
        const double t  = r.time[k - 1] + (r.time[k] - r.time[k - 1]) * f0 / (f0 - f1);
        if (f0 < 0 && f1 >= 0 && r.contact_start < 0)
          r.contact_start = t;
        if (f0 >= 0 && f1 < 0)
          r.contact_end = t;
      }
    // The plateau: the mean force over the middle half of the pulse.
    double sum = 0;
    unsigned int n = 0;
    for (unsigned int k = 0; k < r.force.size(); ++k)
      if (r.time[k] > r.contact_start + 0.25 * (r.contact_end - r.contact_start) &&
          r.time[k] < r.contact_end - 0.25 * (r.contact_end - r.contact_start))
        sum += r.force[k], ++n;
    r.plateau = n > 0 ? sum / n : 0;
    const auto motion = solver.body_motions();
    r.v_short         = motion[0].momentum[0] / motion[0].mass;
    r.v_long          = plate ? 0 : motion[1].momentum[0] / motion[1].mass;
    r.momentum        = motion[0].momentum[0] + (plate ? 0 : motion[1].momentum[0]);

    // The independent account: the kinetic energy of the scheme,
    // ½ Σ m v^{n+½}·v^{n+3/2}, from the nodal velocities, and Σ_e V_e w(σ_e)
    // from the stresses. (½ Σ m |v^{n+½}|² alone differs from it by the
    // work of half a step, up to a quarter of (ω Δt)² of the energy in the
    // mesh's highest modes, which the impact excites.)
    const Solver::EnergyBalance e = solver.energies();
    double                      kinetic = 0;
    {
      const auto &v = solver.get_velocity();
      const auto &m = solver.get_mass();
      for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
        kinetic += 0.5 * m.local_element(i) * previous_velocity.local_element(i) * v.local_element(i);
      kinetic = dealii::Utilities::MPI::sum(kinetic, communicator);
    }
    double strain = 0;
    const auto &                elements = solver.get_elements();
    for (unsigned int k = 0; k < elements.size(); ++k)
      strain += elements.reference_volume[k] *
                bodies[0].material->strain_energy_density(elements.states[k].stress);
    strain = dealii::Utilities::MPI::sum(strain, communicator);
    const double independent_total = kinetic + strain + e.plastic +
                                     e.contact + e.hourglass + e.bulk_viscosity;
    r.balance_error     = e.relative_error();
    r.independent_error = (independent_total - e.initial_kinetic - e.external_work) / r.kinetic0;
    r.contact_energy    = e.contact;
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const double       c       = std::sqrt(E / rho);
  for (const std::string interface : {"two surface", "single surface", "rigid plate"})
    for (const std::string method : {"kinematic", "penalty", "penalty (no push)"})
      for (const bool viscosity : {false, true})
        {
          const bool plate = interface == "rigid plate";
          if (plate && method == "penalty (no push)")
            continue; // an entry of the node-to-surface interfaces

          const Result      r     = run(MPI_COMM_WORLD, interface, method, viscosity);
          const std::string what  = interface + ", " + method +
                                   (viscosity ? ", bulk viscosity" : ", no bulk viscosity");
          if (rank == 0)
            {
              if (!plate)
                check(std::abs(r.momentum - r.momentum0) <= 1e-9 * r.momentum0, what + ": momentum exact");
              check(std::abs(r.balance_error) <= 5e-3,
                    what + ": energy balance within 0.5 % (" + fmt(100 * r.balance_error, 1) + " %)");
              check(std::abs(r.independent_error - r.balance_error) <= 1e-3,
                    what + ": nodal velocities + stress energy give the same error within 0.1 % (" +
                      fmt(100 * r.independent_error, 1) + " %)");
              check(r.contact_energy >= -1e-3 * r.kinetic0,
                    what + ": the contact creates no energy (its work " +
                      fmt(r.contact_energy / r.kinetic0, 1) + " of the impact energy)");
              // Frictionless and undamped, the penalty springs return what
              // they store once the bars part. A node on the edge of the
              // long bar's end face lies in the plane of its side face; if
              // that plane's tilts were counted, its contact would drop and
              // come back as a deep one held by the penetration offset
              // (doc/formulation.md, "Node-to-surface contact"): with bulk
              // viscosity the bars then stuck together, 34 % of the impact
              // energy lost in the contact.
              if (method == "penalty" && !plate)
                check(r.contact_energy <= 0.03 * r.kinetic0,
                      what + ": the frictionless penalty contact keeps at most 3 % of the impact energy");
              // 'Penalty release = no push': the springs stop the approach and
              // never throw the bars apart, so the pulse ends at 2 L_s / c
              // and the short bar is left at rest, as in 1-D theory. The
              // price (doc/formulation.md, "Penalty release"): the bound also
              // clips the springs' own oscillation while the bars press, and
              // the contact keeps about a fifth of the impact energy (0.20 /
              // 0.18 measured) where the elastic springs keep 2 %.
              if (method == "penalty (no push)")
                {
                  const double duration = r.contact_end - r.contact_start;
                  check(testing::relatively_close(duration, 2 * L_s / c, 0.02),
                        what + ": contact lasts " + fmt(duration * 1e6, 3) + " us at half force, 2 L_s/c = " +
                          fmt(2 * L_s / c * 1e6, 3) + " us (within 2 %)");
                  check(std::abs(r.v_short) <= 0.05 * v0 && std::abs(r.v_long - v0 * L_s / L_l) <= 0.05 * v0,
                        what + ": short bar " + fmt(r.v_short, 2) + " m/s (theory 0), long bar " +
                          fmt(r.v_long, 2) + " m/s (theory 0.5, within 5 % of v0)");
                  check(r.contact_energy <= 0.25 * r.kinetic0,
                        what + ": the contact keeps at most 25 % of the impact energy (" +
                          fmt(r.contact_energy / r.kinetic0, 2) + ")");
                }
              if (method == "kinematic")
                {
                  const double duration = r.contact_end - r.contact_start;
                  const double force    = (plate ? 1 : 0.5) * rho * c * a * a * v0;
                  check(testing::relatively_close(r.plateau, force, 0.02),
                        what + ": contact force " + fmt(r.plateau / 1e3, 3) + " kN, " +
                          (plate ? "ρ c A v0 = " : "½ ρ c A v0 = ") + fmt(force / 1e3, 3) +
                          " kN (within 2 %)");
                  // On the plate the end layer of nodes (h / (2 L_s) = 5 % of
                  // the bar's mass) is stopped within one step, inelastically:
                  // the contact dissipates about that share of the energy
                  // (it books it), which shortens the pulse and slows the
                  // rebound; both converge with h.
                  const double tolerance = plate ? 0.05 : 0.02;
                  check(testing::relatively_close(duration, 2 * L_s / c, tolerance),
                        what + ": contact lasts " + fmt(duration * 1e6, 3) + " us at half force, 2 L_s/c = " +
                          fmt(2 * L_s / c * 1e6, 3) + " us (within " + fmt(100 * tolerance, 1) + " %)");
                  if (plate)
                    check(std::abs(r.v_short + v0) <= 0.1 * v0 && r.contact_energy <= 0.1 * r.kinetic0,
                          what + ": the bar leaves at " + fmt(r.v_short, 2) +
                            " m/s (theory -1, within 10 %: the end layer's loss)");
                  else
                    check(std::abs(r.v_short) <= 0.05 * v0 && std::abs(r.v_long - v0 * L_s / L_l) <= 0.05 * v0,
                          what + ": short bar " + fmt(r.v_short, 2) + " m/s (theory 0), long bar " +
                            fmt(r.v_long, 2) + " m/s (theory 0.5, within 5 % of v0)");
                }
            }
          if (n_ranks > 1)
            if (const auto serial = testing::on_rank_zero_alone(
                  [&](const MPI_Comm comm) { return run(comm, interface, method, viscosity); }))
              check(testing::worst_relative_to_peak(r.force, serial->force) <= 1e-6,
                    what + ": 1 and " + std::to_string(n_ranks) +
                      " ranks: contact force history within 1e-6 of its peak");
        }
  // Bars twice as long at ν = 0.3: the end faces bulge, and the nodes on
  // their edges sit in the planes of the other bar's side faces. The
  // penalty layer's compliance (doc/formulation.md, "Why: the penalty's
  // compliance") allows 10 % of v0 and of the contact time here.
  for (const std::string method : {"penalty", "penalty (no push)"})
  for (const bool viscosity : {false, true})
    {
      const Result      r    = run(MPI_COMM_WORLD, "two surface", method, viscosity, 0.3, 2);
      const std::string what = "two surface, " + method + ", nu = 0.3, bars of 1 and 2 m" +
                               (viscosity ? ", bulk viscosity" : ", no bulk viscosity");
      if (rank == 0)
        {
          check(std::abs(r.v_short) <= 0.1 * v0 && std::abs(r.v_long - v0 * L_s / L_l) <= 0.1 * v0,
                what + ": short bar " + fmt(r.v_short, 2) + " m/s (theory 0), long bar " + fmt(r.v_long, 2) +
                  " m/s (theory 0.5, within 10 % of v0)");
          check(testing::relatively_close(r.contact_end - r.contact_start, 4 * L_s / c, 0.1),
                what + ": contact lasts " + fmt((r.contact_end - r.contact_start) * 1e6, 3) +
                  " us at half force, 2 L_s/c = " + fmt(4 * L_s / c * 1e6, 3) + " us (within 10 %)");
        }
    }
  return rank == 0 ? testing::finish() : 0;
}
