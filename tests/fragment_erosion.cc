// Erosion of small fragments ('Erosion/Fragment size limit',
// doc/formulation.md, "Small spinning fragments"). Three bodies of Table 1
// ice at -1 °C, 0.05 m elements, no contact:
//   bar   0.6 x 0.1 x 0.1 m, fixed at x = 0 and pulled at x = 0.6 until it
//         fails in tension (as in test 'erosion'): its pieces hang on the
//         fixed and the driven nodes, so they are not free;
//   chip  one free element at rest, 0.5 m away;
//   cube  3 x 3 x 3 free elements at rest.
// With the limit 24, the first removal (triggered by the bar's failure) takes
// the chip, and only the chip, with the bar's failed elements: the bar's
// two pieces (40 elements, so at least one within the limit) stay because
// they are held, the cube because it is larger than the limit. Without the
// limit (0) only the bar's elements go. Checks against independent references: the
// element counts (the chip's one element, the cube's 27 kept), nodal mass +
// eroded mass = initial mass to round-off, and the energy balance within 1 %
// in both runs; 1 and 2 ranks (the chip lies on one rank).

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  struct Result
  {
    unsigned int initial = 0, eroded = 0, by_fragments = 0;
    double       mass_error = 0, worst_balance = 0;
  };


  Result
  run(const unsigned int limit)
  {
    dealii::ParameterHandler prm;
    const std::string block = R"(
        set Shape = block
        subsection Temperature profile
          set Model = constant
          set Surface temperature = -1
        end
        subsection Shapes
          subsection block
            set Element size = 0.05
)";
    read_parameters(prm, R"(
      set Mode = collision
      subsection Bodies
        set Names = bar, chip, cube
        subsection bar
)" + block + R"(
            set Size = 0.6, 0.1, 0.1
          end
        end
        subsection Boundary conditions
          set Fixed nodes = plane x 0
          set Driven nodes = plane x 0.6
          set Driven velocity = 1, 0, 0
        end
      end
      subsection chip
)" + block + R"(
            set Origin = 0, 0.6, 0
            set Size = 0.05, 0.05, 0.05
          end
        end
      end
      subsection cube
)" + block + R"(
            set Origin = 0.3, 0.6, 0
            set Size = 0.15, 0.15, 0.15
          end
        end
      end
    end
    subsection Contact
      set Interfaces = none
    end
    subsection Time
      set End time = 1.5e-3
    end
    subsection Erosion
      set Fragment size limit = )" + std::to_string(limit) + R"(
    end
  )",
                    false);
    Collision::Run run;
    run.parse_parameters(prm);
    auto solver = run.make_solver(MPI_COMM_WORLD);

    Result       r;
    const double initial_mass = solver->total_mass();
    r.initial                 = solver->n_active_elements();
    // Up to the first removal that erodes, and 20 steps on.
    unsigned int stop = 0;
    while (!solver->finished() && (stop == 0 || solver->get_step() < stop))
      {
        solver->advance();
        if (solver->get_step() % 10 == 0)
          {
            r.worst_balance = std::max(r.worst_balance, std::abs(solver->energies().relative_error()));
            if (stop == 0 && solver->n_eroded() > 0)
              stop = solver->get_step() + 20;
          }
      }
    r.eroded       = solver->n_eroded();
    r.by_fragments = solver->n_fragment_elements_failed();
    r.mass_error   = std::abs(solver->total_mass() + solver->eroded_mass() - initial_mass) / initial_mass;
    return r;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const Result kept    = run(0);
  const Result removed = run(24);
  if (root)
    {
      check(kept.initial == 48 + 1 + 27 && removed.initial == kept.initial,
            "76 elements: bar 48, chip 1, cube 27");
      check(kept.eroded > 0 && kept.by_fragments == 0,
            "limit 0: the bar fails (" + std::to_string(kept.eroded) +
              " elements) and no fragment is removed");
      check(removed.by_fragments == 1, "limit 24: the free chip (1 element) is removed with the "
                                       "bar's failed elements, not the cube (27) nor the bar's "
                                       "held pieces");
      check(removed.eroded == removed.by_fragments + kept.eroded,
            "the same bar elements fail in both runs (" + std::to_string(kept.eroded) + ")");
      check(kept.mass_error < 1e-12 && removed.mass_error < 1e-12,
            "nodal mass + eroded mass = initial mass in both runs");
      check(kept.worst_balance < 0.01 && removed.worst_balance < 0.01,
            "energy balance within 1 % throughout in both runs");
    }
  return root ? testing::finish() : 0;
}
