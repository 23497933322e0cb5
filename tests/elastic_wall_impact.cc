// Elastic block hitting a rigid wall (doc/formulation.md): a 0.4 x 0.2 x 0.2 m block
// of linear elastic ice moving at 5 m/s strikes a fixed, frictionless rigid
// plane and rebounds. References: conservation of energy (the sum of
// kinetic, elastic, contact and hourglass energy stays at the initial kinetic
// energy within 1 %, with no dissipation switched on), conservation of
// momentum (the wall reverses it: after separation the momentum is -p0 to
// within the energy left in vibration), and separation: the contact lasts at
// least the one-dimensional 2 L / c_p and ends before the run does.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  dealii::ParameterHandler                 prm;
  declare_parameters(prm);
  prm.parse_input_from_string(R"(
    set Mode = collision
    subsection Bodies
      subsection iceberg
        set Shape = block
        set Material model = linear elastic
        subsection Shapes
          subsection block
            set Size = 0.4, 0.2, 0.2
            set Origin = 0.001, 0, 0
            set Element size = 0.025
          end
        end

        subsection Boundary conditions
          set Initial velocity = -5, 0, 0
        end
      end
    end

    subsection Contact
      subsection rigid plate
        set Point = 0, 0, 0
        set Normal = 1, 0, 0
        set Velocity = 0, 0, 0
      end
    end
    subsection Contact
      set Friction coefficient = 0
    end
    subsection Element
      set Bulk viscosity = false
    end
    subsection Time
      set End time = 8e-4
    end
  )");
  Collision::Run run;
  run.parse_parameters(prm);
  auto solver = run.make_solver(MPI_COMM_WORLD);

  const auto momentum = [&]() {
    double p = 0;
    for (unsigned int i = 0; i < solver->get_velocity().locally_owned_size(); i += 3)
      p += solver->get_mass().local_element(i) * solver->get_velocity().local_element(i);
    return dealii::Utilities::MPI::sum(p, MPI_COMM_WORLD);
  };
  const double p0 = momentum();
  const double E0 = solver->energies().initial_kinetic;
  double       worst_drift = 0, first_contact = -1, last_contact = -1;
  while (!solver->finished())
    {
      solver->advance();
      if (solver->get_step() % 5 != 0)
        continue;
      if (solver->contact_report(false).n_contact_nodes > 0)
        {
          if (first_contact < 0)
            first_contact = solver->get_time();
          last_contact = solver->get_time();
        }
      const auto e = solver->energies();
      worst_drift  = std::max(worst_drift, std::abs(e.total() - E0) / E0);
    }
  const double p1 = momentum();
  const double duration = last_contact - first_contact;
  const double c_p = 3769.5;
  check(worst_drift < 0.01, "total energy drift below 1 % (" +
                              std::string(worst_drift < 1e-3 ? "< 0.1 %" : fmt(100 * worst_drift, 2) + " %") + ")");
  check(p1 / p0 < 0 && std::abs(p1) > 0.9 * std::abs(p0) && std::abs(p1) <= 1.001 * std::abs(p0),
        "momentum reversed: p1/p0 = " + fmt(p1 / p0, 3) + " (ideal -1; the rest is vibration)");
  check(duration >= 2 * 0.4 / c_p && last_contact < solver->get_time() - 1e-5,
        "contact of " + fmt(duration * 1e6, 2) + " us (>= 2L/c_p = " + fmt(2 * 0.4 / c_p * 1e6, 3) +
          " us), then separation");
  return testing::finish();
}
