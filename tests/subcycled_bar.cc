// Multi-rate time stepping (doc/formulation.md, "Multi-rate time
// stepping") on a free bar of one material and two components: a 0.5 m
// "fine" part meshed n times finer along the axis than the 1 m "coarse"
// part, so that the coarse part's stable step is n times the run's and
// 'Time/Subcycling' updates it every 4th step (its first layer, on the
// nodes it shares with the fine part, every step). The fine part starts at
// v0, the coarse one at rest, ν = 0: one-dimensional wave theory (equal
// impedance on both sides) gives the stress -ρ c v0 / 2 behind both fronts
// and no wave reflected at the junction, and the coarse part's momentum
// grows at ½ ρ c A v0 until the fine part's free end is heard back at
// 2 L_f / c.
// Checks, with bulk viscosity off and on, for n = 4.4 at the defaults
// (the coarse part's interval 0.82 of its stable step) and n = 8.8 with
// 'Subcycling safety factor = 0.45' (0.41 of it): the coarse part at rate
// 4; its momentum rate within 1 % of ½ ρ c A v0; the stress behind the
// front in the fine part next to the junction (where a wave reflected by
// the change of rate would be) within 1 % of -ρ c v0 / 2; total momentum
// exact; after 20 transits of the bar, the energy balance and the
// independent account (nodal velocities plus the element stresses' strain
// energy) within 1 % (0.82; measured -0.3 / +0.6 % without / with bulk
// viscosity, which the slow elements book from their interval's mean
// strain rate) and 0.2 % (0.41); the coarse part's
// momentum history within 2.5 % (0.82) and 1 % (0.41) of its peak of the
// single-rate run's. On 2 ranks the reference is the serial run. And a
// checkpoint written inside an interval of rate 4, resumed: bit for bit.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/solver/checkpoint.h>
#include <ice_impact/solver/explicit_solver.h>

#include <cmath>
#include <memory>

#include "elastic_material.h"
#include "serial_reference.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double L_f = 0.5, L_c = 1, a = 0.1, h = 0.05, v0 = 1;
  constexpr double E = 9.5e9, rho = 900;

  struct Result
  {
    std::string         rates;
    std::vector<double> coarse_momentum; ///< each step
    double              momentum_rate = 0, stress_behind_front = 0, momentum0 = 0, momentum = 0;
    double              balance_error = 0, independent_error = 0;
    unsigned int        steps = 0;
    double              first_step = 0; ///< the run's first time step
  };

  /** Σ m v_x over the owned nodes with X_x beyond @p x0. */
  double
  momentum_beyond(const Solver::ExplicitSolver &solver, const double x0)
  {
    const auto &X = solver.get_reference_position();
    const auto &v = solver.get_velocity();
    const auto &m = solver.get_mass();
    double      p = 0;
    for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
      if (X.local_element(i) > x0)
        p += m.local_element(i) * v.local_element(i);
    return dealii::Utilities::MPI::sum(p, solver.get_communicator());
  }

  /** The bar with @p n_fine cells along the fine part (4.4 or 8.8 per coarse cell), set up. */
  std::unique_ptr<Solver::ExplicitSolver>
  make_solver(const MPI_Comm communicator, const unsigned int n_fine, const bool subcycling,
              const double subcycling_safety, const bool bulk_viscosity)
  {
    std::vector<Solver::Body> bodies(1);
    bodies[0].name            = "bar";
    bodies[0].component_names = {"fine", "coarse"};
    auto mesh                 = std::make_shared<dealii::Triangulation<3>>();
    std::vector<std::vector<double>> steps(3, std::vector<double>(2, a / 2));
    steps[0].assign(n_fine, L_f / n_fine);
    steps[0].insert(steps[0].end(), static_cast<unsigned int>(std::lround(L_c / h)), h);
    dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, steps, dealii::Point<3>(0, 0, 0),
                                                      dealii::Point<3>(L_f + L_c, a, a));
    for (const auto &cell : mesh->active_cell_iterators())
      cell->set_material_id(cell->center()[0] < L_f ? 0 : 1);
    bodies[0].mesh     = mesh;
    bodies[0].material = testing::linear_elastic(E, 0, rho);
    bodies[0].boundary_conditions.initial_velocity = dealii::Tensor<1, 3>({v0, 0., 0.});
    bodies[0].boundary_conditions.initial_velocity_region =
      Solver::NodeSelector("box -1 -1 -1 " + std::to_string(L_f - 1e-6) + " 1 1", "Initial velocity region");

    Solver::ElementSettings element;
    element.bulk_viscosity = bulk_viscosity;
    Solver::TimeSettings time;
    time.end_time                 = 20 * (L_f + L_c) / std::sqrt(E / rho);
    time.subcycling               = subcycling;
    time.subcycling_safety_factor = subcycling_safety;
    return std::make_unique<Solver::ExplicitSolver>(communicator, bodies,
                                                    std::vector<std::shared_ptr<Contact::Interface>>(), element,
                                                    time);
  }


  Result
  run(const MPI_Comm communicator, const unsigned int n_fine, const bool subcycling, const double subcycling_safety,
      const bool bulk_viscosity)
  {
    const double c          = std::sqrt(E / rho);
    const auto   solver_ptr = make_solver(communicator, n_fine, subcycling, subcycling_safety, bulk_viscosity);
    Solver::ExplicitSolver &solver = *solver_ptr;
    solver.setup();
    const Solver::Body &body = solver.get_bodies()[0];

    Result r;
    r.rates     = solver.subcycling_description();
    r.momentum0 = solver.body_motions()[0].momentum[0];
    r.first_step = solver.get_time_step();
    // The coarse part's momentum (the junction's layer of nodes excluded)
    // at 0.5 and 1.5 L_f / c: its rate. The fine part's stress over its
    // last quarter at 0.75 L_f / c, when the front has passed it and the
    // free end's echo has not come back.
    double p_early = 0, t_early = 0, p_late = 0, t_late = 0;
    // All rates end their interval at the end of a step count divisible by 4.
    while (!solver.finished() || solver.get_step() % 4 != 0)
      {
        solver.advance();
        const double t = solver.get_time(), p = momentum_beyond(solver, L_f + h / 4);
        r.coarse_momentum.push_back(p);
        if (t_early == 0 && t >= 0.5 * L_f / c)
          t_early = t, p_early = p;
        if (t_late == 0 && t >= 1.5 * L_f / c)
          t_late = t, p_late = p;
        if (r.stress_behind_front == 0 && t >= 0.75 * L_f / c)
          {
            const auto &elements = solver.get_elements();
            double      sum = 0, volume = 0;
            for (unsigned int e = 0; e < elements.size(); ++e)
              {
                const auto &cell = solver.get_element_cells()[e];
                if (cell->center()[0] > 0.75 * L_f && cell->center()[0] < L_f)
                  sum += elements.reference_volume[e] * elements.states[e].stress[0][0],
                    volume += elements.reference_volume[e];
              }
            r.stress_behind_front = dealii::Utilities::MPI::sum(sum, communicator) /
                                    dealii::Utilities::MPI::sum(volume, communicator);
          }
      }
    r.momentum_rate = (p_late - p_early) / (t_late - t_early);
    r.momentum      = solver.body_motions()[0].momentum[0];
    r.steps         = solver.get_step();

    // The independent account: ½ Σ m v² of the nodal velocities and
    // Σ_e V_e w(σ_e) of the stresses, after a step in which every rate
    // ended its interval. (The account's kinetic product ½ Σ m v^{n+½}·
    // v^{n+3/2} differs from ½ Σ m v² by the work of half a step, which a
    // subcycled impulse makes r² times larger: the two accounts measure
    // the scheme from two sides.)
    const Solver::EnergyBalance e = solver.energies();
    double                      kinetic = 0;
    {
      const auto &v = solver.get_velocity();
      const auto &m = solver.get_mass();
      for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
        kinetic += 0.5 * m.local_element(i) * v.local_element(i) * v.local_element(i);
      kinetic = dealii::Utilities::MPI::sum(kinetic, communicator);
    }
    double      strain   = 0;
    const auto &elements = solver.get_elements();
    for (unsigned int k = 0; k < elements.size(); ++k)
      strain += elements.reference_volume[k] * body.material->strain_energy_density(elements.states[k].stress);
    strain = dealii::Utilities::MPI::sum(strain, communicator);
    const double independent_total = kinetic + strain + e.plastic + e.hourglass + e.bulk_viscosity;
    r.balance_error     = e.relative_error();
    r.independent_error = (independent_total - e.initial_kinetic - e.external_work) / e.initial_kinetic;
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
  struct Case
  {
    unsigned int n_fine;
    double       safety, energy_tolerance, history_tolerance;
  };
  for (const Case k : {Case{44, 0.9, 1e-2, 0.025}, Case{88, 0.45, 2e-3, 0.01}})
    for (const bool viscosity : {false, true})
      {
        const Result      single = run(MPI_COMM_WORLD, k.n_fine, false, k.safety, viscosity);
        const Result      r      = run(MPI_COMM_WORLD, k.n_fine, true, k.safety, viscosity);
        const std::string what   = "fine part " + fmt(k.n_fine / (L_f / h), 2) + " times finer, subcycling safety " +
                                 fmt(k.safety, 2) + (viscosity ? ", bulk viscosity" : ", no bulk viscosity");
        if (rank == 0)
          {
            check(r.rates == "'bar/coarse' every 4 steps", what + ": subcycling " + r.rates);
            const double force = 0.5 * rho * c * a * a * v0;
            check(testing::relatively_close(r.momentum_rate, force, 0.01),
                  what + ": the coarse part's momentum grows at " + fmt(r.momentum_rate / 1e3, 3) +
                    " kN, ½ ρ c A v0 = " + fmt(force / 1e3, 3) + " kN (within 1 %)");
            check(testing::relatively_close(r.stress_behind_front, -0.5 * rho * c * v0, 0.01),
                  what + ": stress behind the front next to the junction " + fmt(r.stress_behind_front / 1e6, 3) +
                    " MPa, -ρ c v0 / 2 = " + fmt(-0.5 * rho * c * v0 / 1e6, 3) +
                    " MPa (within 1 %: no wave reflected by the change of rate)");
            check(std::abs(r.momentum - r.momentum0) <= 1e-9 * r.momentum0, what + ": momentum exact");
            check(std::abs(r.balance_error) <= k.energy_tolerance && std::abs(r.independent_error) <= k.energy_tolerance,
                  what + ": after 20 transits the energy balance (" + fmt(100 * r.balance_error, 1) +
                    " %) and the independent account (" + fmt(100 * r.independent_error, 1) + " %) within " +
                    fmt(100 * k.energy_tolerance, 2) + " %");
            const std::size_t n = std::min<std::size_t>(r.coarse_momentum.size(), 2 * (L_f + L_c) / c / r.first_step);
            const double history = testing::worst_relative_to_peak(r.coarse_momentum, single.coarse_momentum, n);
            check(history <= k.history_tolerance,
                  what + ": the coarse part's momentum over the first two transits within " +
                    fmt(100 * k.history_tolerance, 2) + " % of its peak of the single-rate run's");
            std::cout << what << ": history " << history << ", balance " << r.balance_error << ", independent "
                      << r.independent_error << ", single-rate balance " << single.balance_error << std::endl;
          }
        if (n_ranks > 1)
          if (const auto serial = testing::on_rank_zero_alone(
                [&](const MPI_Comm comm) { return run(comm, k.n_fine, true, k.safety, viscosity); }))
            check(testing::worst_relative_to_peak(r.coarse_momentum, serial->coarse_momentum) <= 1e-6,
                  what + ": 1 and " + std::to_string(n_ranks) +
                    " ranks: the coarse part's momentum history within 1e-6 of its peak");
      }
  // Restart: a checkpoint after step 101 (inside an interval of rate 4)
  // resumed by a new solver; the coarse part's momentum up to step 400 must
  // be the uninterrupted run's, bit for bit.
  {
    const auto record = [](Solver::ExplicitSolver &solver, const unsigned int last) {
      std::vector<double> p;
      while (solver.get_step() < last)
        {
          solver.advance();
          p.push_back(momentum_beyond(solver, L_f + h / 4));
        }
      return p;
    };
    auto a = make_solver(MPI_COMM_WORLD, 44, true, 0.9, true);
    a->setup();
    std::vector<double> reference = record(*a, 101);
    Solver::write_checkpoint(*a, "subcycled_restart", "");
    const std::vector<double> after = record(*a, 400);
    auto                      b     = make_solver(MPI_COMM_WORLD, 44, true, 0.9, true);
    b->resume(Solver::find_checkpoint("subcycled_restart"));
    const std::vector<double> resumed = record(*b, 400);
    if (rank == 0)
      check(resumed == after && b->subcycling_description() == "'bar/coarse' every 4 steps",
            "resumed inside an interval of rate 4: the coarse part's momentum bit for bit");
  }
  return rank == 0 ? testing::finish() : 0;
}
