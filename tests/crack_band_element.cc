// Tensile failure in a crack band, one element (doc/ice_model.md, "Crack
// band"): a cube of Tsai-Wu ice, h = 0.1 m, an eighth of a larger cube
// (symmetry planes x = y = z = 0), pulled hydrostatically by a tension on
// its three outer faces ramped to 4 MPa over 1 ms (a negative 'Pressure',
// damped by 'Mass damping'), past the cut-off p < -2 MPa = -sigma_t.
// References (Bazant & Oh 1983, linear softening):
//  - G_f = 100 J/m^2 (h below 2 G_f K / sigma_t^2 = 0.40 m): the element
//    erodes when its volumetric strain, 3 u / h at the loaded corner,
//    passes 2 G_f / (sigma_t h) = 1e-3 (in that step), having dissipated
//    G_f per unit area of crack, G_f h^2 = 1 J (within 3 %; booked as the
//    plastic dissipation), and the energy balance closes to 1e-4 (the
//    load-controlled element accelerates past the peak);
//  - G_f = 1 J/m^2 (the default; the limit is 4.0 mm): the run warns that
//    1 of 1 elements snaps back, with the limit, and the element erodes in
//    the step of the cut-off, as 'erode'.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/material/material_model.h>
#include <ice_impact/utilities/warnings.h>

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
    double t_cut = -1, t_eroded = -1, dissipated = 0, remainder = 0, worst_balance = 0, last_pressure = 0;
    /** Volumetric strain 3 u_max / h the step before the erosion and in its step. */
    double strain_before = 0, strain_eroded = 0;
    std::string warnings;
  };

  Result
  run(const double fracture_energy)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    std::ostringstream       G_f;
    G_f << fracture_energy;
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
                set Tensile failure = erode (crack band)
                set Fracture energy = )" + G_f.str() + R"(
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
        set End time = 2e-3
      end
    )");
    Result     r;
    const auto previous = set_warning_sink([&](const std::string &w) { r.warnings += w + "\n"; });
    Collision::Run run;
    run.parse_parameters(prm);
    auto solver = run.make_solver(MPI_COMM_WORLD);
    set_warning_sink(previous);
    constexpr double K = 9.5e9 / (3 * (1 - 2 * 0.3)), V = 1e-3;
    while (!solver->finished())
      {
        solver->advance();
        const auto & elements = solver->get_elements();
        const double strain   = 3 * solver->get_displacement().linfty_norm() / 0.1;
        if (elements.states[0].failed)
          {
            r.t_eroded      = solver->get_time();
            r.strain_eroded = strain;
            break;
          }
        r.strain_before = strain;
        const double p = Material::pressure(elements.states[0].stress);
        if (r.t_cut < 0 && p < -2e6)
          r.t_cut = solver->get_time();
        r.last_pressure = p;
        // The dissipation so far, and what the eroding step's last Δd
        // books at most: (1 - d) w V with w = p² / (2K) (hydrostatic).
        r.dissipated    = solver->energies().plastic;
        r.remainder     = (1 - elements.fade[0]) * p * p / (2 * K) * V;
        r.worst_balance = std::max(r.worst_balance, std::abs(solver->energies().relative_error()));
      }
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  constexpr double E = 9.5e9, nu = 0.3, h = 0.1, sigma_t = 2e6;
  const double     K = E / (3 * (1 - 2 * nu));

  {
    const double G_f = 100, eps_0 = 2 * G_f / (sigma_t * h);
    const Result r   = run(G_f);
    check(r.t_cut > 0 && r.t_eroded > r.t_cut && r.warnings.empty(),
          "G_f = 100 J/m^2: softens after the cut-off, then erodes; no snap-back warning");
    check(r.strain_before < eps_0 && eps_0 <= r.strain_eroded,
          "eroded in the step in which the volumetric strain passed 2 G_f / (sigma_t h) = " +
            fmt(eps_0, 4) + " (" + fmt(r.strain_before, 4) + " before it, " + fmt(r.strain_eroded, 4) +
            " after; the tension is load-controlled, so past the peak the element accelerates)");
    check(testing::relatively_close(r.dissipated + 0.5 * r.remainder, G_f * h * h, 0.03) &&
            r.dissipated <= G_f * h * h * 1.001 && r.dissipated + r.remainder >= G_f * h * h * 0.999,
          "dissipated " + fmt(r.dissipated, 4) + " J before the eroding step (+ at most " +
            fmt(r.remainder, 2) + " J in it), G_f h^2 = " + fmt(G_f * h * h, 4) + " J (within 3 %)");
    check(r.worst_balance < 1e-4,
          "the energy balance closes while it softens (worst " + fmt(r.worst_balance, 2) + ")");
  }
  {
    const Result r     = run(1.);
    const double limit = 2 * 1. * K / (sigma_t * sigma_t);
    check(r.warnings.find("1 of 1 elements") != std::string::npos &&
            r.warnings.find(fmt(1e3 * limit, 3)) != std::string::npos,
          "G_f = 1 J/m^2: the snap-back is reported (limit 2 G_f K / sigma_t^2 = " + fmt(1e3 * limit, 3) +
            " mm): " + r.warnings.substr(0, r.warnings.find(':')));
    check(r.t_cut < 0 && r.t_eroded > 0 && r.last_pressure > -2e6,
          "and the element erodes in the step of the cut-off (p = " + fmt(r.last_pressure / 1e6, 3) +
            " MPa the step before)");
  }
  return testing::finish();
}
