// Dilatational wave speed (doc/formulation.md): a confined bar (all lateral faces on
// symmetry planes, so uniaxial strain) of linear elastic ice is given a
// velocity step at one end. The front must travel at
// c_p = sqrt((λ + 2μ)/ρ) = sqrt(E (1 - ν) / ((1 + ν)(1 - 2ν) ρ)) within 2 %,
// measured from the times at which the particle velocity at two stations
// reaches half the imposed value; and behind the front the particle velocity
// must equal the imposed one with stress ρ c_p v (1D wave theory).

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
            set Size = 2.0, 0.1, 0.1
            set Element size = 0.02
          end
        end

        subsection Boundary conditions
          set Driven nodes = plane x 0
          set Driven velocity = 1, 0, 0
          set Symmetry planes = y 0; y 0.1; z 0; z 0.1
        end
      end
    end

    subsection Contact
      set Interfaces = none
    end
    subsection Element
      set Bulk viscosity = false
    end
    subsection Time
      set End time = 4e-4
    end
  )");
  Collision::Run run;
  run.parse_parameters(prm);
  auto solver = run.make_solver(MPI_COMM_WORLD);

  const double E = 9.5e9, nu = 0.3, rho = 900;
  const double c_ref = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));

  // Owned DoF of the x velocity of the node at (x, 0, 0), or -1.
  const auto &X    = solver->get_reference_position();
  const auto  find = [&](const double x) {
    for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
      if (std::abs(X.local_element(i) - x) < 1e-9 && std::abs(X.local_element(i + 1)) < 1e-9 &&
          std::abs(X.local_element(i + 2)) < 1e-9)
        return static_cast<int>(i);
    return -1;
  };
  const double stations[2] = {0.5, 1.5};
  double       arrival[2]  = {-1, -1};
  double       previous[2] = {0, 0};
  double       behind_velocity = 0, behind_stress = 0;
  while (!solver->finished())
    {
      const double t0 = solver->get_time();
      solver->advance();
      for (unsigned int s = 0; s < 2; ++s)
        {
          const int    i = find(stations[s]);
          const double v = dealii::Utilities::MPI::max(
            i >= 0 ? solver->get_velocity().local_element(i) : -1e30, MPI_COMM_WORLD);
          // v is the mid-step velocity: interpolate the crossing of 0.5.
          const double t_mid = 0.5 * (t0 + solver->get_time()) + 0.5 * solver->get_time_step();
          if (arrival[s] < 0 && v >= 0.5 && previous[s] < 0.5)
            arrival[s] = t_mid - (v - 0.5) / (v - previous[s]) * solver->get_time_step();
          previous[s] = v;
        }
      if (arrival[1] > 0 && behind_velocity == 0)
        {
          // Behind the front (at x = 0.5, long after it passed): v and σ_xx.
          const int i     = find(0.5);
          behind_velocity = dealii::Utilities::MPI::max(
            i >= 0 ? solver->get_velocity().local_element(i) : -1e30, MPI_COMM_WORLD);
          double stress = 0, volume = 0;
          auto & elements = solver->get_elements();
          for (unsigned int e = 0; e < elements.size(); ++e)
            {
              const auto c = solver->get_element_cells()[e]->center();
              if (c[0] > 0.3 && c[0] < 0.7)
                {
                  stress += elements.states[e].stress[0][0];
                  volume += 1;
                }
            }
          behind_stress = dealii::Utilities::MPI::sum(stress, MPI_COMM_WORLD) /
                          dealii::Utilities::MPI::sum(volume, MPI_COMM_WORLD);
          break;
        }
    }
  const double c = (stations[1] - stations[0]) / (arrival[1] - arrival[0]);
  check(testing::relatively_close(c, c_ref, 0.02),
        "wave speed " + fmt(c, 5) + " m/s (c_p = " + fmt(c_ref, 5) + " m/s, within 2%)");
  check(testing::relatively_close(behind_velocity, 1.0, 0.02),
        "particle velocity behind the front " + fmt(behind_velocity, 3) + " m/s (imposed 1)");
  check(testing::relatively_close(-behind_stress, rho * c_ref * 1.0, 0.03),
        "stress behind the front " + fmt(-behind_stress / 1e6, 4) + " MPa (rho c v = " +
          fmt(rho * c_ref / 1e6, 4) + " MPa)");
  return testing::finish();
}
