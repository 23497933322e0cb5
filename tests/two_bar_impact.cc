// Head-on impact of two identical elastic bars through the eroding
// two-surface contact (doc/formulation.md, "Contact"). Bar 1 (body tag 0)
// moves at v0 onto bar 2 (tag 1) at rest, 0.1 mm away. One-dimensional wave
// theory (ν = 0, so the bars are in uniaxial stress and strain alike):
// contact lasts 2L/c with c = sqrt(E/ρ), after which the velocities have
// exchanged -- bar 1 at rest, bar 2 at v0 -- and no energy is lost. Checks:
// contact duration within 2 % of 2L/c, mean bar velocities within 2 % of
// v0, energy balance within 1 % and the contact energy back to ~0 after
// separation, momentum exact. The bars meet at x = L, which on 2 ranks is
// the partition boundary: the node and the face in contact are owned by
// different ranks. Reference there: the serial run, contact force history
// within 1e-6 of its peak.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <cmath>

#include "serial_reference.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double L = 1, a = 0.01, gap = 1e-4, v0 = 1;
  constexpr double E = 9.5e9, rho = 900;
  constexpr unsigned int n = 400; // elements per bar

  struct History
  {
    std::vector<double> time, force; ///< contact force on bar 2 (x)
    double              v1 = 0, v2 = 0, momentum0 = 0, momentum = 0;
    double              contact_start = -1, contact_end = -1;
    double              balance_error = 0, contact_energy_end = 0, kinetic0 = 0, kinetic_end = 0;
  };

  /** Bar @p k (0 or 1) of n elements along x, the second one beyond the gap. */
  std::shared_ptr<dealii::Triangulation<3>>
  bar(const unsigned int k)
  {
    auto         mesh = std::make_shared<dealii::Triangulation<3>>();
    const double x0   = k * (L + gap);
    dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {n, 1, 1}, dealii::Point<3>(x0, 0, 0),
                                                      dealii::Point<3>(x0 + L, a, a));
    return mesh;
  }

  History
  run(const MPI_Comm communicator)
  {
    dealii::ParameterHandler prm;
    Material::declare_parameters(prm);
    Contact::declare_parameters(prm);
    prm.parse_input_from_string(R"(
      subsection Material models
        subsection linear elastic
          set Young's modulus = 9.5e9
          set Poisson's ratio = 0
          set Density         = 900
        end
      end
      subsection Contact
        set Interfaces = two surface
        set Friction coefficient = 0
        subsection two surface
          set Bodies = bar 1, bar 2
        end
      end
    )");
    std::vector<Solver::Body> bodies(2);
    for (unsigned int k = 0; k < 2; ++k)
      {
        bodies[k].name     = "bar " + std::to_string(k + 1);
        bodies[k].mesh     = bar(k);
        bodies[k].material = Material::create("linear elastic", prm);
      }
    // Bar 1 strikes bar 2, which is at rest.
    bodies[0].boundary_conditions.initial_velocity = dealii::Tensor<1, 3>({v0, 0., 0.});
    std::vector<std::shared_ptr<Contact::Interface>> interfaces;
    for (auto &i : Contact::create_interfaces(prm))
      interfaces.push_back(std::move(i));
    Solver::ElementSettings element;
    Solver::TimeSettings    time;
    const double            c = std::sqrt(E / rho);
    time.end_time             = gap / v0 + 2.6 * L / c;
    Solver::ExplicitSolver solver(communicator, bodies, interfaces, element, time);
    solver.setup();

    History    h;
    const auto bar_velocities = [&](double &v1, double &v2, double &momentum) {
      const auto &X = solver.get_reference_position();
      const auto &v = solver.get_velocity();
      const auto &m = solver.get_mass();
      double      p[2] = {0, 0}, mass[2] = {0, 0};
      for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
        {
          const unsigned int bar = X.local_element(i) > L + gap / 2;
          p[bar] += m.local_element(i) * v.local_element(i);
          mass[bar] += m.local_element(i);
        }
      for (unsigned int b = 0; b < 2; ++b)
        {
          p[b]    = dealii::Utilities::MPI::sum(p[b], communicator);
          mass[b] = dealii::Utilities::MPI::sum(mass[b], communicator);
        }
      v1       = p[0] / mass[0];
      v2       = p[1] / mass[1];
      momentum = p[0] + p[1];
    };
    double v1, v2;
    bar_velocities(v1, v2, h.momentum0);
    h.kinetic0 = solver.energies().kinetic;

    while (!solver.finished())
      {
        solver.advance();
        // Force on bar 2: the interface's nodal forces at x > L.
        const auto &X     = solver.get_reference_position();
        const auto &f     = solver.get_interface_force(0);
        double      force = 0;
        for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
          if (X.local_element(i) > L + gap / 2)
            force += f.local_element(i);
        const auto report = solver.interface_report(0);
        h.time.push_back(solver.get_time());
        h.force.push_back(dealii::Utilities::MPI::sum(force, communicator));
        if (report.n_contact_nodes > 0 && h.contact_start < 0)
          h.contact_start = solver.get_time() - solver.get_time_step() / 2;
        if (report.n_contact_nodes > 0)
          h.contact_end = solver.get_time() + solver.get_time_step() / 2;
      }
    bar_velocities(h.v1, h.v2, h.momentum);
    const Solver::EnergyBalance e = solver.energies();
    h.balance_error               = e.relative_error();
    h.contact_energy_end          = e.contact;
    h.kinetic_end                 = e.kinetic;
    return h;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const History      h       = run(MPI_COMM_WORLD);
  if (rank == 0)
    {
      const double c        = std::sqrt(E / rho);
      const double duration = h.contact_end - h.contact_start;
      check(testing::relatively_close(duration, 2 * L / c, 0.02),
            "contact lasts " + fmt(duration * 1e6, 4) + " us, 2L/c = " + fmt(2 * L / c * 1e6, 4) +
              " us (within 2%)");
      check(std::abs(h.v1) <= 0.02 * v0 && testing::relatively_close(h.v2, v0, 0.02),
            "velocities exchange: bar 1 " + fmt(h.v1, 2) + " m/s, bar 2 " + fmt(h.v2, 4) +
              " m/s (v0 = 1 m/s, within 2%)");
      check(std::abs(h.momentum - h.momentum0) <= 1e-9 * std::abs(h.momentum0),
            "momentum conserved to 1e-9");
      check(std::abs(h.balance_error) < 0.01,
            "energy balance closes within 1% (" + fmt(100 * h.balance_error, 2) + " %)");
      check(testing::relatively_close(h.kinetic_end, h.kinetic0, 0.01),
            "kinetic energy after separation " + fmt(h.kinetic_end / h.kinetic0, 4) +
              " of the impact energy (within 1%)");
      check(std::abs(h.contact_energy_end) < 0.01 * h.kinetic0,
            "contact energy after separation below 1% of the impact energy");
    }
  if (n_ranks > 1)
    if (const auto serial = testing::on_rank_zero_alone(run))
      check(testing::worst_relative_to_peak(h.force, serial->force) <= 1e-6 &&
              std::abs(serial->v2 - h.v2) <= 1e-6 * v0,
            "1 and " + std::to_string(n_ranks) +
              " ranks: contact force history within 1e-6 of its peak, bar velocities "
              "within 1e-6 m/s");
  return rank == 0 ? testing::finish() : 0;
}
