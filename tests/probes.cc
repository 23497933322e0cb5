// Output/Probes (doc/running.md, "Probes"): an elastic bar (nu = 0, so
// one-dimensional) moving at -5 m/s is held at x = 0 from t = 0 on. The
// held end sends a compressive wave; the free end moves at -v0 until it
// arrives (L/c), then at +v0 until the tensile reflection arrives (3L/c):
// its displacement is the triangle wave of one-dimensional theory,
// between -v0 L/c and +v0 L/c. Three probes: the whole bar ('box' around
// it), its free end face ('plane x'), and the node nearest a point off the
// free corner ('nearest'). References:
//  - the whole bar's probe velocity times the bar's mass rho V equals the
//    body's momentum column (a separate sum);
//  - until the wave's numerical front can reach the free end (0.8 L/c)
//    the end probes move exactly as -v0 t;
//  - the free end's extreme displacements are -v0 L/c and +v0 L/c of
//    1-D theory (within 3 %), at L/c and 3L/c (within 3 % of L/c); the
//    nearest-node probe, one node of that face, agrees with the face.
// Run on 1 and 2 ranks through the ice-impact run (parameter file, CSV).

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>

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
  constexpr double L = 0.4, v0 = 5, E = 9e9, rho = 900, A = 0.05 * 0.05;
  dealii::ParameterHandler prm;
  declare_parameters(prm, {"bar"});
  prm.parse_input_from_string(R"(
    set Mode = collision
    subsection Bodies
      set Names = bar
      subsection bar
        set Shape = block
        set Material model = linear elastic
        subsection Material models
          subsection linear elastic
            set Young's modulus = 9e9
            set Poisson's ratio = 0
            set Density = 900
          end
        end
        subsection Shapes
          subsection block
            set Size = 0.4, 0.05, 0.05
            set Origin = 0, 0, 0
            set Element size = 0.0125
          end
        end
        subsection Boundary conditions
          set Initial velocity = -5, 0, 0
          set Fixed nodes = plane x 0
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
      set End time = 5e-4
    end
    subsection Output
      set Directory = probes_output
      set Overwrite existing output = true
      set Plots = false
      set Time history interval = 1
      set Probes = bar: bar: box -1 -1 -1 1 1 1, end: bar: plane x 0.4, corner: bar: nearest 0.41 0.04 0.06
    end
  )");
  Collision::Run run;
  run.parse_parameters(prm);
  std::ostringstream log;
  run.execute(log, MPI_COMM_WORLD);
  MPI_Barrier(MPI_COMM_WORLD);
  if (!root)
    return 0;

  const testing::TimeHistory history("probes_output/time_history.csv");
  for (const char *name : {"ux:bar", "vx:bar", "ux:end", "ux:corner", "uy:corner", "momentum_x:bar"})
    check(history.has(name), std::string("time_history.csv has the column ") + name);
  const auto &rows = history.rows;
  const auto &at   = history;

  const double mass = rho * L * A, c = std::sqrt(E / rho), transit = L / c;
  double       worst_momentum = 0, worst_flight = 0;
  double       low = 0, high = 0, t_low = 0, t_high = 0, worst_corner = 0;
  for (const auto &row : rows)
    {
      const double t = at(row, "time"), u = at(row, "ux:end");
      worst_momentum = std::max(worst_momentum, std::abs(at(row, "vx:bar") * mass - at(row, "momentum_x:bar")) /
                                                  (mass * v0));
      if (t < 0.8 * transit)
        for (const char *name : {"ux:end", "ux:corner"})
          worst_flight = std::max(worst_flight, std::abs(at(row, name) + v0 * t));
      if (u < low)
        std::tie(low, t_low) = std::make_pair(u, t);
      if (u > high)
        std::tie(high, t_high) = std::make_pair(u, t);
      worst_corner = std::max(worst_corner, std::abs(at(row, "ux:corner") - u) + std::abs(at(row, "uy:corner")));
    }
  // CSV values carry 9 significant digits.
  check(worst_momentum < 1e-7, "whole-bar probe: rho V v = the body's momentum (worst " +
                                 fmt(worst_momentum, 2) + " of m v0)");
  check(worst_flight < 1e-11, "until the wave can reach the free end the end probes move at -v0 (worst " +
                                fmt(worst_flight, 2) + " m)");
  const double amplitude = v0 * transit;
  check(std::abs(low + amplitude) < 0.03 * amplitude && std::abs(t_low - transit) < 0.03 * transit,
        "free end's least displacement " + fmt(low * 1e3, 4) + " mm at " + fmt(t_low * 1e6, 3) +
          " us (1-D: " + fmt(-amplitude * 1e3, 4) + " mm at L/c = " + fmt(transit * 1e6, 3) + " us)");
  check(std::abs(high - amplitude) < 0.03 * amplitude && std::abs(t_high - 3 * transit) < 0.03 * transit,
        "free end's largest displacement " + fmt(high * 1e3, 4) + " mm at " + fmt(t_high * 1e6, 3) +
          " us (1-D: " + fmt(amplitude * 1e3, 4) + " mm at 3L/c = " + fmt(3 * transit * 1e6, 3) + " us)");
  check(worst_corner < 0.03 * amplitude, "the nearest-node probe follows the free face (worst " +
                                           fmt(worst_corner / amplitude * 100, 2) + " % of v0 L/c)");
  if (testing::failures() == 0) std::filesystem::remove_all("probes_output");
  return testing::finish();
}
