// The default, non-local failure criterion gives one pressure-area curve at
// any time step (doc/validation_sphere_rigid_plate.md, "Non-local failure").
// The README default scenario, prm/sphere_rigid_plate_quick.prm (1 m
// hemisphere, 100 mm elements, -1 °C, rigid plate at 2 m/s, eroding
// self-contact), with the default criterion (Eq. 2 on values averaged over
// 0.1 m), crushed to δ = 50 mm (nominal area 0.31 m²) on all ranks at
// safety factor 0.9 and 0.45. Reference: a converged result does not depend
// on the step. With the paper's local criterion the same pair of runs
// differs by 132 % at 0.25 m² (the tensile split after the first failure
// at 0.12 m² takes a different path at each step); checked here: the
// nominal pressure at 0.10, 0.15, 0.20 and 0.25 m² agrees within 2 %, and
// the energy balance closes within 0.1 % in both runs. Measured values go
// to the log only.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  struct Curve
  {
    std::vector<std::pair<double, double>> samples; // (nominal area, normal force)
    double                                 energy_error = 0;

    /** The nominal pressure [MPa] at @p area, linear between the samples around it. */
    double
    pressure_at(const double area) const
    {
      for (std::size_t i = 1; i < samples.size(); ++i)
        if (samples[i - 1].first <= area && area <= samples[i].first && samples[i].first > samples[i - 1].first)
          {
            const double w = (area - samples[i - 1].first) / (samples[i].first - samples[i - 1].first);
            return ((1 - w) * samples[i - 1].second + w * samples[i].second) / area / 1e6;
          }
      return std::nan("");
    }
  };

  Curve
  crush(const double safety_factor)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input(std::string(ICE_IMPACT_SOURCE_DIR) + "/prm/sphere_rigid_plate_quick.prm");
    prm.enter_subsection("Time");
    prm.set("End time", "0.025"); // δ = 50 mm at 2 m/s
    prm.set("Safety factor", std::to_string(safety_factor));
    prm.leave_subsection();
    prm.enter_subsection("Output");
    prm.set("Directory", "output_" + std::to_string(safety_factor));
    prm.set("Overwrite existing output", "true");
    prm.set("Plots", "false");
    prm.leave_subsection();
    Collision::Run run;
    run.parse_parameters(prm);
    auto solver = run.make_solver(MPI_COMM_WORLD);

    Curve curve;
    while (!solver->finished())
      {
        solver->advance();
        if (solver->get_step() % 10 == 0)
          {
            const auto c = solver->contact_report(true);
            curve.samples.emplace_back(c.nominal_area, c.normal_force);
          }
      }
    curve.energy_error = std::abs(solver->energies().relative_error());
    return curve;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  const Curve coarse = crush(0.9);
  const Curve fine   = crush(0.45);
  if (root)
    {
      for (const double area : {0.10, 0.15, 0.20, 0.25})
        {
          const double p = coarse.pressure_at(area), q = fine.pressure_at(area);
          std::cout << "A = " << area << " m2: p = " << p << " MPa (safety 0.9), " << q
                    << " MPa (0.45), ISO 19906 " << 7.40 * std::pow(area, -0.70) << " MPa" << std::endl;
          check(std::isfinite(p) && std::isfinite(q) && testing::relatively_close(p, q, 0.02),
                "nominal pressure at A = " + fmt(area, 2) +
                  " m^2 agrees at safety factor 0.9 and 0.45 within 2 %");
        }
      std::cout << "energy balance errors " << coarse.energy_error << ", " << fine.energy_error
                << std::endl;
      check(coarse.energy_error < 1e-3 && fine.energy_error < 1e-3,
            "energy balance closes within 0.1 % in both runs");
      return testing::finish();
    }
  return 0;
}
