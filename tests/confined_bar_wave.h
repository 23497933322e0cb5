#pragma once

// The confined bar of the wave-speed tests: 2 m of linear elastic ice, 10 cm
// square, every lateral face on a symmetry plane (uniaxial strain), given a
// velocity of 1 m/s at x = 0, bulk viscosity off. Measures the arrival of
// the front (the particle velocity crossing 0.5 m/s) at x = 0.5 and 1.5 m
// and, at the second arrival, the particle velocity at x = 0.5 m and the
// mean σ_xx of the elements between 0.3 and 0.7 m: the quantities that 1-D
// wave theory gives (c_p, the imposed velocity, ρ c_p v).

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <string>

namespace testing
{
  struct BarWave
  {
    /** Front speed from the two arrival times [m/s]. */
    double speed = 0;
    /** Behind the front: particle velocity [m/s] and σ_xx [Pa]. */
    double velocity = 0, stress = 0;
  };

  /** The confined bar's wave with its ice as elements of @p technology. */
  inline BarWave
  confined_bar_wave(const std::string &technology)
  {
    using namespace IceImpact;
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(R"(
      set Mode = collision
      subsection Bodies
        subsection iceberg
          set Shape = block
          set Material model = linear elastic
          set Element technology = )" + technology + R"(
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

    // Owned DoF of the x velocity of the node at (x, 0, 0), or -1.
    const auto &X    = solver->get_reference_position();
    const auto  find = [&](const double x) {
      for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
        if (std::abs(X.local_element(i) - x) < 1e-9 && std::abs(X.local_element(i + 1)) < 1e-9 &&
            std::abs(X.local_element(i + 2)) < 1e-9)
          return static_cast<int>(i);
      return -1;
    };
    const auto velocity_at = [&](const double x) {
      const int i = find(x);
      return dealii::Utilities::MPI::max(i >= 0 ? solver->get_velocity().local_element(i) : -1e30,
                                         MPI_COMM_WORLD);
    };
    const double stations[2] = {0.5, 1.5};
    double       arrival[2] = {-1, -1}, previous[2] = {0, 0};
    while (!solver->finished() && arrival[1] < 0)
      {
        const double t0 = solver->get_time();
        solver->advance();
        for (unsigned int s = 0; s < 2; ++s)
          {
            // v is the mid-step velocity: interpolate the crossing of 0.5.
            const double v     = velocity_at(stations[s]);
            const double t_mid = 0.5 * (t0 + solver->get_time()) + 0.5 * solver->get_time_step();
            if (arrival[s] < 0 && v >= 0.5 && previous[s] < 0.5)
              arrival[s] = t_mid - (v - 0.5) / (v - previous[s]) * solver->get_time_step();
            previous[s] = v;
          }
      }
    BarWave wave;
    wave.speed    = (stations[1] - stations[0]) / (arrival[1] - arrival[0]);
    wave.velocity = velocity_at(0.5);
    double      stress = 0, count = 0;
    const auto &elements = solver->get_elements();
    for (unsigned int e = 0; e < elements.size(); ++e)
      {
        const auto c = solver->get_element_cells()[e]->center();
        if (c[0] > 0.3 && c[0] < 0.7)
          {
            stress += elements.states[e].stress[0][0];
            count += 1;
          }
      }
    wave.stress =
      dealii::Utilities::MPI::sum(stress, MPI_COMM_WORLD) / dealii::Utilities::MPI::sum(count, MPI_COMM_WORLD);
    return wave;
  }
} // namespace testing
