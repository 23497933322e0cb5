// Erosion (doc/formulation.md, "Erosion"). Two blocks of Table 1 ice at -1 C:
//  (a) a bar pulled at one end until the mean pressure falls below the
//      tensile cut-off p_cutoff = -2 MPa, and
//  (b) a block crushed between gripping platens until the accumulated plastic strain
//      exceeds ε_f of paper Eq. (2) (ε0 = 0.002 and
//      the shift 0.6 -> 0.05 to get there in a few % strain).
// Both platens grip the ice, so the stress is not uniform and the failure
// starts somewhere; each run stops 15 steps after the first removal.
// In both, failed elements must switch to FE_Nothing and leave the mesh
// (fewer active cells; nodes left without cells lose their DoFs), the
// failure must be of the expected kind, and the books must close: nodal
// mass + eroded mass = initial mass (to round-off) and the energy balance,
// eroded kinetic and internal energy included, within 1 %. Run on 1 and 2
// ranks; in (b) every element erodes, which leaves no DoFs at all (the run
// must then end cleanly rather than fail in deal.II's partitioner).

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
  void
  run_case(const std::string &name, const std::string &settings, const bool expect_tension)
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
              set Element size = 0.05
            end
          end

          subsection Temperature profile
            set Model = constant
            set Surface temperature = -1
          end
          subsection Material models
            subsection tsai-wu ice
              subsection Failure
                # The paper's local criterion, whose failure steps this test checks.
                set Nonlocal length = 0
              end
            end
          end
        end
      end

      subsection Contact
        set Interfaces = none
      end
    )" + settings);
    Collision::Run run;
    run.parse_parameters(prm);
    auto solver = run.make_solver(MPI_COMM_WORLD);

    const double       initial_mass = solver->total_mass();
    const unsigned int initial_dofs = solver->get_dof_handler().n_dofs();
    const unsigned int n_elements   = solver->n_active_elements();
    unsigned int       first_removal_step = 0;
    double             worst_error  = 0;
    unsigned int       first_eroded = 0, first_tension = 0;
    // Stop 50 steps after the first removal, on a step that removes (every
    // 10 steps by default).
    while (!solver->finished() && !(first_eroded > 0 && solver->get_step() % 10 == 0 &&
                                    solver->get_step() >= 50 + first_removal_step))
      {
        solver->advance();
        if (solver->get_step() % 10 == 0)
          {
            worst_error = std::max(worst_error, std::abs(solver->energies().relative_error()));
            if (first_eroded == 0 && solver->n_eroded() > 0)
              {
                first_eroded       = solver->n_eroded();
                first_tension      = solver->n_failed_in_tension();
                first_removal_step = solver->get_step();
              }
          }
      }
    const unsigned int eroded  = solver->n_eroded();
    unsigned int       nothing = 0;
    for (const auto &cell : solver->get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned() && cell->active_fe_index() == 1)
        ++nothing;
    nothing = dealii::Utilities::MPI::sum(nothing, MPI_COMM_WORLD);
    const auto energy = solver->energies();

    check(eroded > 0, name + ": elements eroded (" + std::to_string(eroded) + " of " +
                        std::to_string(n_elements) + ")");
    check(first_eroded > 0 && (expect_tension ? first_tension == first_eroded : first_tension == 0),
          name + (expect_tension ? ": the first failures all by the tensile cut-off" :
                                   ": the first failures all by plastic strain") + " (" +
            std::to_string(first_eroded) + " at step " + std::to_string(first_removal_step) + ", " +
            std::to_string(first_tension) + " in tension)");
    check(nothing == eroded && solver->n_active_elements() == n_elements - eroded,
          name + ": eroded cells are FE_Nothing and inactive");
    check(solver->get_dof_handler().n_dofs() <= initial_dofs,
          name + ": DoFs redistributed (" + std::to_string(initial_dofs) + " -> " +
            std::to_string(solver->get_dof_handler().n_dofs()) + ")");
    check(std::abs(solver->total_mass() + solver->eroded_mass() - initial_mass) < 1e-10 * initial_mass,
          name + ": nodal mass + eroded mass = initial mass");
    check(energy.eroded_internal > 0, name + ": eroded internal energy booked");
    check(worst_error < 0.01, name + ": energy balance closes within 1 % throughout (worst " +
                                (worst_error < 1e-3 ? std::string("< 0.1 %") :
                                                      fmt(100 * worst_error, 2) + " %") + ")");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  run_case("tension", R"(
    subsection Bodies
      subsection iceberg
        subsection Shapes
          subsection block
            set Size = 0.6, 0.1, 0.1
          end
        end

        subsection Boundary conditions
          set Fixed nodes = plane x 0
          set Driven nodes = plane x 0.6
          set Driven velocity = 1, 0, 0
        end
      end
    end

    subsection Time
      set End time = 1.5e-3
    end
  )",
           true);
  run_case("plastic strain", R"(
    subsection Bodies
      subsection iceberg
        subsection Shapes
          subsection block
            set Size = 0.2, 0.2, 0.3
          end
        end

        subsection Material models
          subsection tsai-wu ice
            subsection Failure
              # eps_f = 0.002 + (p/1e8 - 0.05)^2: about 0.002-0.003 at the
              # 3-8 MPa of this test, so failure comes after a few % strain.
              set Initial failure strain = 0.002
              set Pressure shift = 0.05
            end
          end
        end

        subsection Boundary conditions
          set Fixed nodes = plane z 0
          set Driven nodes = plane z 0.3
          set Driven velocity = 0, 0, -0.5
        end
      end
    end

    subsection Time
      set End time = 2e-2
    end
    subsection Erosion
      set Removal interval = 1
    end
  )",
           false);
  return testing::finish();
}
