// Checkpoint and restart with a deformable hull (doc/running.md,
// "Checkpoint and restart"): the prism striking the FPSO collision window
// (tests/prism_window.h, the edge 0.4 mm from the plating), whose solid shells carry selective mass scaling
// and whose outer plating is a master surface of two-surface contact.
// Run A writes a checkpoint at step 150, while the prism presses on the
// plating, and goes on to step 300; run B resumes from that checkpoint on
// the same ranks. Reference: run A itself -- every quantity of
// time_history.csv (energies, contact force and areas, per interface and
// per component) must agree at every 5th step to 1e-12 relative, and the
// resumed run's energy balance must close within 1 %. A resume that
// rebuilt the nodes but not the mass-scaling groups ran the hull unscaled
// at the scaled time step and turned a web-frame element inside out within
// 7 steps. Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>

#include <ice_impact/solver/checkpoint.h>

#include <cmath>
#include <filesystem>

#include "eroding_sphere.h"
#include "sampled_history.h"
#include "prism_window.h"
#include "tests.h"

using namespace IceImpact;
using testing::fmt;

namespace
{
  constexpr unsigned int checkpoint_step = 150, last_step = 300;

  using testing::History;

  /** Advance to last_step, a row every 5 steps; a checkpoint on the way if asked. */
  History
  advance(Solver::ExplicitSolver &solver, const std::string &checkpoint_folder = "")
  {
    return testing::sampled_history(solver, last_step, checkpoint_step, checkpoint_folder, "");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  // The striking edge 0.4 mm from the plating (3 sqrt(3)/2 = 2.5981 m):
  // contact from step 20 or so on.
  const Collision::Run run = testing::prism_window("restart_hull_collision_output", R"(
    subsection Bodies
      subsection iceberg
        subsection Placement
          set Translation = -2.5985, 0, 0
        end
      end
    end
  )");
  const auto check = [&](const bool ok, const std::string &what) {
    if (rank == 0)
      testing::check(ok, what);
  };

  auto          a         = run.make_solver(MPI_COMM_WORLD);
  const double  scaled    = a->added_mass();
  const History reference = advance(*a, "restart_hull_a");
  // Column 22: the nodes in contact at the ice-hull interface.
  check(scaled > 0, "the solid shells carry selective mass scaling");
  check(reference[checkpoint_step / 5 - 1][22] > 0,
        "the prism presses on the plating when the checkpoint is written");

  auto b = run.create_solver(MPI_COMM_WORLD);
  b->resume(Solver::find_checkpoint("restart_hull_a"));
  const History resumed = advance(*b);

  const std::size_t offset = checkpoint_step / 5;
  double            worst  = resumed.size() + offset == reference.size() ? 0 : 1e300;
  for (unsigned int i = 0; i < resumed.size() && worst < 1e300; ++i)
    for (unsigned int j = 0; j < reference[0].size(); ++j)
      {
        const double x = reference[i + offset][j], y = resumed[i][j];
        if (x != y)
          worst = std::max(worst, std::abs(x - y) / std::max(std::abs(x), std::abs(y)));
      }
  check(worst <= 1e-12, "resumed run reproduces every time-history column to 1e-12 relative (" +
                          std::string(worst == 0 ? "bitwise" : "worst " + fmt(worst, 2)) + ")");
  // Column 18: the energy balance error relative to the external work.
  check(std::abs(resumed.back()[18]) < 0.01, "the resumed run's energy balance closes within 1 %");
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank != 0)
    return 0;
  std::filesystem::remove_all("restart_hull_a");
  return testing::finish();
}
