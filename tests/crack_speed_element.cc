// Tensile failure at crack speed, one element (doc/ice_model.md, "Tensile
// failure at crack speed"): a cube of Tsai-Wu ice, h = 0.1 m, an eighth of a
// larger cube (symmetry planes x = y = z = 0), pulled hydrostatically by a
// tension on its three outer faces ramped to 4 MPa over 1 ms (a negative
// 'Pressure', damped by 'Mass damping'), until its pressure passes the
// cut-off p < -2 MPa. With 'Tensile failure = erode
// (crack speed)' its damage d then grows by Δt v_c / h each step, so the
// element must erode t_f = h / v_c after the step in which the cut-off
// was first met, within one step; v_c = 0.3 c_R, c_R the Rayleigh speed of
// the paper's ice from E, ν, ρ (an independent evaluation here: Viktorov's
// approximation c_R / c_s = (0.862 + 1.14 ν) / (1 + ν), good to 0.5 %).
// While it fades the energy balance -- the work of the faded stress, the
// released elastic energy booked as dissipation -- closes to 1e-5. With 'erode' the element goes in the
// step of the cut-off.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/material/material_model.h>

#include <cmath>
#include <sstream>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  struct Result
  {
    double t_cut = -1, t_eroded = -1, dt = 0, worst_balance = 0, last_pressure = 0;
  };

  Result
  run(const std::string &tensile_failure)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(R"(
      set Mode = collision
      subsection Bodies
        subsection iceberg
          set Shape = block
          subsection Shapes
            subsection block
              set Size = 0.1, 0.1, 0.1
              set Element size = 0.1
            end
          end
          subsection Material models
            subsection tsai-wu ice
              subsection Failure
                # The element's own values (the non-local average lags a step).
                set Nonlocal length = 0
                set Tensile failure = )" + tensile_failure + R"(
              end
            end
          end
          subsection Boundary conditions
            set Symmetry planes = x 0; y 0; z 0
            set Pressure boundaries = 1, 3, 5
            set Pressure = -4e6 * t / 1e-3
            set Mass damping = 2e4
          end
        end
      end
      subsection Contact
        set Interfaces = none
      end
      subsection Time
        set End time = 1e-3
      end
    )");
    Collision::Run run;
    run.parse_parameters(prm);
    auto       solver = run.make_solver(MPI_COMM_WORLD);
    Result     r;
    while (!solver->finished() && r.t_eroded < 0)
      {
        solver->advance();
        const auto &elements = solver->get_elements();
        if (elements.states[0].failed)
          {
            r.t_eroded = solver->get_time();
            break;
          }
        const double p = Material::pressure(elements.states[0].stress);
        if (r.t_cut < 0 && (p < -2e6 || elements.fade[0] > 0))
          r.t_cut = solver->get_time();
        r.last_pressure = p;
        r.worst_balance = std::max(r.worst_balance, std::abs(solver->energies().relative_error()));
        r.dt            = solver->get_time_step();
      }
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  constexpr double E = 9.5e9, nu = 0.3, rho = 900, h = 0.1;
  const double     c_s = std::sqrt(E / (2 * (1 + nu)) / rho);
  const double     c_R = c_s * (0.862 + 1.14 * nu) / (1 + nu);
  const double     t_f = h / (0.3 * c_R);

  const Result instant = run("erode");
  check(instant.t_cut < 0 && instant.t_eroded > 0 && instant.last_pressure > -2e6,
        "erode: the element goes in the step of the cut-off (p = " + fmt(instant.last_pressure / 1e6, 3) +
          " MPa the step before)");
  const Result fading = run("erode (crack speed)");
  check(fading.t_cut > 0 && fading.t_eroded > 0 &&
          std::abs(fading.t_eroded - fading.t_cut - t_f) <= fading.dt,
        "erode (crack speed): eroded " + fmt((fading.t_eroded - fading.t_cut) * 1e6, 4) +
          " us after the cut-off, h / (0.3 c_R) = " + fmt(t_f * 1e6, 4) + " us (within one step, " +
          fmt(fading.dt * 1e6, 3) + " us)");
  check(fading.worst_balance < 1e-5, "the energy balance closes while it fades (worst " +
                                       fmt(fading.worst_balance, 2) + ")");
  return testing::finish();
}
