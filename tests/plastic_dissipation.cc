// Plastic energy is the dissipation of plastic flow (doc/formulation.md,
// "Energy account"): the kernel accumulates V σ:Δεp from each model's plastic
// strain increment, and elastic energy is the rest of the stress work.
//
// 1. Linear-elastic impact (the block of elastic_wall_impact striking a
//    rigid wall through penalty springs, with bulk viscosity, so that the
//    hypoelastic update and the trapezoidal work differ from ½ σ:C⁻¹:σ):
//    plastic energy is exactly 0 at every step, the balance closes to 1e-3,
//    and elastic energy stays within 2 % of the impact energy of
//    ½ σ:C⁻¹:σ V (which the old definition, plastic = work − ½ σ:C⁻¹:σ V,
//    reported as "plastic"; printed).
// 2. J2 steel (bilinear, σ0 = 285 MPa, H = 1 GPa) stretched in uniaxial stress
//    (symmetry planes x = 0, y = 0, z = 0, driven face z = L, small-strain
//    kinematics) to ε = 2 %: every element dissipates, in closed form for
//    its accumulated plastic strain εp, ∫ σy dεp = V (σ0 εp + ½ H εp²), and
//    εp = (E ε − σ0)/(E + H) of the homogeneous bar. The plastic energy meets
//    both within 0.5 %, and the balance closes to 1e-3.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  std::unique_ptr<Solver::ExplicitSolver>
  make(const std::string &text)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(text);
    Collision::Run run;
    run.parse_parameters(prm);
    return run.make_solver(MPI_COMM_WORLD);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  {
    auto solver = make(R"(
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
        set Friction coefficient = 0
        subsection rigid plate
          set Point = 0, 0, 0
          set Normal = 1, 0, 0
          set Velocity = 0, 0, 0
        end
      end
      subsection Time
        set End time = 4e-4
      end
    )");
    const double E0            = solver->energies().initial_kinetic;
    double       worst_plastic = 0, worst_error = 0, worst_old = 0;
    while (!solver->finished())
      {
        solver->advance();
        const auto e = solver->energies();
        worst_plastic = std::max(worst_plastic, std::abs(e.plastic));
        worst_error   = std::max(worst_error, std::abs(e.relative_error()));
        // ½ σ:C⁻¹:σ V of the current stress (small strains: V ≈ V0), the
        // elastic part of the old definition.
        const auto &elements = solver->get_elements();
        double W = 0;
        const double E = 9.5e9, nu = 0.3;
        for (unsigned int k = 0; k < elements.size(); ++k)
          {
            const auto & s  = elements.states[k].stress;
            const double tr = dealii::trace(s);
            W += (0.5 / E) * ((1 + nu) * (s * s) - nu * tr * tr) * elements.reference_volume[k];
          }
        W = dealii::Utilities::MPI::sum(W, MPI_COMM_WORLD);
        worst_old = std::max(worst_old, std::abs(e.elastic - W) / E0);
      }
    check(worst_plastic == 0, "linear elastic impact: plastic energy exactly 0 at every step");
    check(worst_error < 1e-3, "linear elastic impact: energy balance error " +
                                std::string(worst_error < 1e-4 ? "< 1e-4" : "< 1e-3"));
    check(worst_old < 0.02, "linear elastic impact: elastic energy within 2 % of the impact "
                            "energy of 1/2 sigma:C^-1:sigma V (largest difference " +
                              fmt(100 * worst_old, 2) + " %)");
  }
  {
    const double L = 0.1, sigma0 = 285e6, H = 1e9, E = 2.1e11, speed = 0.1, strain = 0.02;
    auto         solver = make(R"(
      set Mode = collision
      subsection Bodies
        subsection iceberg
          set Shape = block
          set Material model = j2 steel
          subsection Shapes
            subsection block
              set Size = 0.1, 0.1, 0.1
              set Element size = 0.025
            end
          end

          subsection Boundary conditions
            set Symmetry planes = x 0; y 0; z 0
            set Driven nodes = plane z 0.1
            set Driven components = z
            set Driven velocity = 0, 0, 0.1
          end
        end
      end

      subsection Contact
        set Interfaces = none
      end
      subsection Element
        set Kinematics = small strain
      end
      subsection Time
        set End time = 0.02
      end
    )");
    while (!solver->finished())
      solver->advance();
    const auto   e        = solver->energies();
    const auto & elements = solver->get_elements();
    double       closed_form = 0, volume = 0;
    for (unsigned int k = 0; k < elements.size(); ++k)
      {
        const double ep = elements.states[k].equivalent_plastic_strain;
        closed_form += elements.reference_volume[k] * (sigma0 * ep + 0.5 * H * ep * ep);
        volume += elements.reference_volume[k];
      }
    closed_form = dealii::Utilities::MPI::sum(closed_form, MPI_COMM_WORLD);
    volume      = dealii::Utilities::MPI::sum(volume, MPI_COMM_WORLD);
    const double eps   = speed * solver->get_time() / L;
    const double ep    = (E * eps - sigma0) / (E + H);
    const double bar   = volume * (sigma0 * ep + 0.5 * H * ep * ep);
    check(std::abs(eps - strain) < 1e-3 * strain, "J2 steel: stretched to " + fmt(100 * eps, 4) + " %");
    check(testing::relatively_close(e.plastic, closed_form, 5e-3),
          "J2 steel: plastic energy " + fmt(e.plastic, 5) + " J, sum of V (s0 ep + H ep^2/2) " +
            fmt(closed_form, 5) + " J (within 0.5 %)");
    check(testing::relatively_close(e.plastic, bar, 5e-3),
          "J2 steel: uniaxial bar, ep = " + fmt(ep, 4) + ": " + fmt(bar, 5) + " J (within 0.5 %)");
    check(std::abs(e.relative_error()) < 1e-3, "J2 steel: energy balance error below 1e-3");
  }
  return testing::finish();
}
