// Dilatational wave speed (doc/formulation.md): a confined bar (all lateral faces on
// symmetry planes, so uniaxial strain) of linear elastic ice is given a
// velocity step at one end. The front must travel at
// c_p = sqrt((λ + 2μ)/ρ) = sqrt(E (1 - ν) / ((1 + ν)(1 - 2ν) ρ)) within 2 %,
// measured from the times at which the particle velocity at two stations
// reaches half the imposed value; and behind the front the particle velocity
// must equal the imposed one with stress ρ c_p v (1D wave theory).

#include <cmath>

#include "confined_bar_wave.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double E = 9.5e9, nu = 0.3, rho = 900;
  const double c_ref = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));
  const testing::BarWave wave = testing::confined_bar_wave("hexahedron");
  check(testing::relatively_close(wave.speed, c_ref, 0.02),
        "wave speed " + fmt(wave.speed, 5) + " m/s (c_p = " + fmt(c_ref, 5) + " m/s, within 2%)");
  check(testing::relatively_close(wave.velocity, 1.0, 0.02),
        "particle velocity behind the front " + fmt(wave.velocity, 3) + " m/s (imposed 1)");
  check(testing::relatively_close(-wave.stress, rho * c_ref * 1.0, 0.03),
        "stress behind the front " + fmt(-wave.stress / 1e6, 4) + " MPa (rho c v = " +
          fmt(rho * c_ref / 1e6, 4) + " MPa)");
  return testing::finish();
}
