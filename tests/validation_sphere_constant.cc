// Paper §3.1 (Fig. 5) as a check: the scenario prm/sphere_rigid_plate_constant.prm
// (1 m hemisphere, 50 mm elements, -1 °C, rigid plate at 2 m/s) run to
// δ = 50 mm on all ranks, with the paper's local failure criterion
// ('Nonlocal length = 0': the agreement the paper reports is that of its own
// model; the default non-local criterion lies above the curve,
// doc/validation_sphere_rigid_plate.md). Reference: the ISO 19906 ALIE design curve
// p = 7.40 A^-0.70 MPa (A in m², Masterson et al. 2007), which the paper's
// simulation follows. Checked: the nominal pressure lies within 20 % of it
// at nominal areas 0.10-0.25 m² (doc/validation_sphere_rigid_plate.md
// reports 0.87-1.10), and the energy balance closes within 0.1 %. Labelled
// 'long' (about 2 minutes on 2 ranks); measured values go to the log only,
// as they vary in the last digits with the CPU.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <iostream>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  dealii::ParameterHandler prm;
  declare_parameters(prm);
  prm.parse_input(std::string(ICE_IMPACT_SOURCE_DIR) + "/prm/sphere_rigid_plate_constant.prm");
  prm.enter_subsection("Time");
  prm.set("End time", "0.025"); // δ = 50 mm at 2 m/s
  prm.leave_subsection();
  prm.enter_subsection("Bodies");
  prm.enter_subsection("iceberg");
  prm.enter_subsection("Material models");
  prm.enter_subsection("tsai-wu ice");
  prm.enter_subsection("Failure");
  prm.set("Nonlocal length", "0");
  for (int i = 0; i < 5; ++i)
    prm.leave_subsection();
  Collision::Run run;
  run.parse_parameters(prm);
  auto solver = run.make_solver(MPI_COMM_WORLD);

  std::vector<std::pair<double, double>> samples; // (nominal area, normal force)
  while (!solver->finished())
    {
      solver->advance();
      if (solver->get_step() % 20 == 0)
        {
          const auto c = solver->contact_report(true);
          samples.emplace_back(c.nominal_area, c.normal_force);
        }
    }
  const double energy_error = std::abs(solver->energies().relative_error());

  if (root)
    {
      for (const double area : {0.10, 0.15, 0.20, 0.25})
        {
          auto nearest = samples.front();
          for (const auto &s : samples)
            if (std::abs(s.first - area) < std::abs(nearest.first - area))
              nearest = s;
          const double p   = nearest.second / nearest.first / 1e6;
          const double iso = 7.40 * std::pow(nearest.first, -0.70);
          std::cout << "A = " << nearest.first << " m2: p = " << p << " MPa, ISO 19906 " << iso
                    << " MPa, ratio " << p / iso << std::endl;
          check(std::abs(nearest.first - area) < 0.01 && testing::relatively_close(p, iso, 0.2),
                "nominal pressure at A = " + fmt(area, 2) + " m^2 within 20% of ISO 19906");
        }
      std::cout << "energy balance error " << energy_error << std::endl;
      check(energy_error < 1e-3, "energy balance closes within 0.1%");
      return testing::finish();
    }
  return 0;
}
