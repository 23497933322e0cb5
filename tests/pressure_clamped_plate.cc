// Clamped square plate under a uniform pressure through the solver's own
// loads (doc/formulation.md, "Pressure and mass damping"): the quarter of a
// plate a = 3.4 m, t = 20 mm of elastic hull steel, 8 x 8 solid shells
// (Element technology = solid shell), clamped edges ('Fixed nodes'), two
// symmetry planes through the centre, 'Pressure boundaries' on the top face
// with 'Pressure' ramped smoothly to q = 500 Pa over three periods of the
// first mode, and 'Mass damping' alpha = 2 omega_1 to settle it. Run by
// the ice-impact run from its parameters. References:
//  - Timoshenko & Woinowsky-Krieger (Table 35): the centre deflection of
//    the clamped plate, w = 0.00126 q a^4 / D, within 3 % (w / t = 0.03:
//    membrane stiffening is negligible); read from a probe at the centre;
//  - the energy account: the pressure's work equals the elastic energy
//    plus the damping's dissipation (balance within 0.1 %, dissipation
//    booked);
//  - Clapeyron's theorem at rest: the stored energy (elastic + the
//    physical hourglass control's) is ½ Σ F_i w_i = ½ q (a/2)² w̄, with w̄
//    the mean deflection of the loaded face weighted by the nodal loads --
//    the lumped masses of the face's nodes have the same weights on this
//    uniform mesh, so a probe of the face gives it (within 1 %).
// Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "tests.h"
#include "time_history.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  constexpr double a = 3.4, t = 0.02, q = 500, E = 2.1e11, nu = 0.3, rho = 7890;
  const double     D      = E * t * t * t / (12 * (1 - nu * nu));
  const double     omega  = 35.99 / (a * a) * std::sqrt(D / (rho * t)); // first mode
  const double     ramp   = 6 * M_PI / omega;
  const double     end    = ramp + 12 / omega;
  const auto       number = [](const double x) {
    std::ostringstream text;
    text.precision(17);
    text << x;
    return text.str();
  };
  dealii::ParameterHandler prm;
  declare_parameters(prm, {"plate"});
  prm.parse_input_from_string(R"(
    set Mode = collision
    subsection Bodies
      set Names = plate
      subsection plate
        set Shape = block
        set Element technology = solid shell
        set Material model = linear elastic
        subsection Material models
          subsection linear elastic
            set Young's modulus = 2.1e11
            set Poisson's ratio = 0.3
            set Density = 7890
          end
        end
        subsection Shapes
          subsection block
            set Size = 1.7, 1.7, 0.02
            set Element size = 0.2125
          end
        end
        subsection Boundary conditions
          set Fixed nodes = plane x 0; plane y 0
          set Symmetry planes = x 1.7; y 1.7
          set Pressure boundaries = 5
          set Pressure = )" + number(q) + " * 0.5 * (1 - cos(3.141592653589793 * min(t / " +
                              number(ramp) + R"(, 1)))
          set Mass damping = )" + number(2 * omega) + R"(
        end
      end
    end
    subsection Contact
      set Interfaces = none
    end
    subsection Time
      set End time = )" + number(end) + R"(
    end
    subsection Output
      set Directory = pressure_clamped_plate_output
      set Overwrite existing output = true
      set Plots = false
      set Time history interval = 100
      set Probes = centre: plate: nearest 1.7 1.7 0.02, top: plate: boundary 5
    end
  )");
  Collision::Run run;
  run.parse_parameters(prm);
  std::ostringstream log;
  run.execute(log, MPI_COMM_WORLD);
  MPI_Barrier(MPI_COMM_WORLD);
  if (!root)
    return 0;

  const testing::TimeHistory history("pressure_clamped_plate_output/time_history.csv");
  const auto &               last   = history.rows.back();
  const double               w      = -history(last, "uz:centre");
  const double               theory = 0.00126 * q * std::pow(a, 4) / D;
  check(testing::relatively_close(w, theory, 0.03),
        "centre deflection " + fmt(w * 1e3, 5) + " mm, 0.00126 q a^4/D = " + fmt(theory * 1e3, 5) +
          " mm (error " + fmt(100 * (w / theory - 1), 2) + " %, within 3 %)");
  const double work = history(last, "external_work"), elastic = history(last, "elastic"),
               damping = history(last, "damping");
  check(std::abs(history(last, "energy_error")) < 1e-3 && damping > 0,
        "pressure work = elastic energy + damping dissipation (balance " +
          fmt(100 * history(last, "energy_error"), 2) + " %)");
  const double stored    = elastic + history(last, "hourglass");
  const double clapeyron = -0.5 * q * (a / 2) * (a / 2) * history(last, "uz:top");
  check(testing::relatively_close(stored, clapeyron, 0.01),
        "at rest the stored energy " + fmt(stored, 5) + " J = ½ q A w_mean = " + fmt(clapeyron, 5) +
          " J (Clapeyron, within 1 %; the damping took " + fmt(100 * damping / work, 2) +
          " % of the pressure's work)");
  if (testing::failures() == 0)
    std::filesystem::remove_all("pressure_clamped_plate_output");
  return testing::finish();
}
