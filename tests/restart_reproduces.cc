// Checkpoint and restart (doc/running.md, "Checkpoint and restart"). The
// spherical iceberg struck by the rigid plate, with eroding single-surface
// contact and elements eroding before and after the checkpoint (the
// partition rebalanced after every removal, so history moves between
// ranks): run A writes a checkpoint at step 250 and goes on to step 500; run
// B resumes from that checkpoint. Reference: run A itself -- every
// quantity of time_history.csv (energies, contact force and areas, per
// interface and per component) must agree at every 5th step to 1e-12
// relative. On 2 ranks also a changed rank count: the 2-rank checkpoint
// resumed on 1 rank, and a 1-rank checkpoint resumed on 2 ranks, each
// compared with the run that wrote it within 1e-6 of each column's peak
// (normal force, kinetic, elastic, plastic energy, external work:
// summation order differs between rank counts; this is the tolerance of
// the rank-count test mpi_contact_erosion). And the same-rank resume once
// more with the ice as fully integrated hexahedra, whose Gauss points are
// saved and migrated with their elements.

#include <deal.II/base/mpi.h>

#include <ice_impact/solver/checkpoint.h>

#include <cmath>
#include <filesystem>

#include "eroding_sphere.h"
#include "sampled_history.h"
#include "serial_reference.h"
#include "tests.h"

using namespace IceImpact;
using testing::fmt;

namespace
{
  constexpr unsigned int checkpoint_step = 250, last_step = 500;

  using testing::History;

  /** Advance to last_step, a row every 5 steps; a checkpoint on the way if asked. */
  History
  advance(Solver::ExplicitSolver &solver, const std::string &checkpoint_folder = "")
  {
    return testing::sampled_history(solver, last_step, checkpoint_step, checkpoint_folder, "caller state\nline 2\n");
  }

  /**
   * Largest |a - b| / scale over the rows after the checkpoint, scale per
   * column: |a| or, if @p relative_to_peak, the column's peak; then only the
   * columns that carry the physics (normal force; kinetic, elastic, plastic
   * energy; external work), not those that are round-off noise (transverse
   * forces) or differences of large numbers (the balance error).
   */
  double
  worst_difference(const History &reference, const History &resumed, const bool relative_to_peak)
  {
    const std::size_t offset = checkpoint_step / 5;
    if (resumed.size() + offset != reference.size())
      return 1e300;
    double worst = 0;
    for (unsigned int j = 0; j < reference[0].size(); ++j)
      {
        if (relative_to_peak && j != 6 && j != 9 && j != 10 && j != 11 && j != 15)
          continue;
        double peak = 0;
        for (const auto &r : reference)
          peak = std::max(peak, std::abs(r[j]));
        for (unsigned int i = 0; i < resumed.size(); ++i)
          {
            const double a = reference[i + offset][j], b = resumed[i][j];
            const double scale = relative_to_peak ? peak : std::max(std::abs(a), std::abs(b));
            if (a != b)
              worst = std::max(worst, std::abs(a - b) / scale);

          }
      }
    return worst;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const Collision::Run run = testing::eroding_sphere();
  // Every rank computes, rank 0 writes the log (deal.II test convention).
  const auto check = [&](const bool ok, const std::string &what) {
    if (rank == 0)
      testing::check(ok, what);
  };

  // A: uninterrupted, writing a checkpoint at checkpoint_step.
  auto               a              = run.make_solver(MPI_COMM_WORLD);
  const History      reference      = advance(*a, "restart_a");
  const unsigned int eroded_at_end  = a->n_eroded();
  const unsigned int eroded_at_save = reference[checkpoint_step / 5 - 1][19];
  check(eroded_at_save > 0 && eroded_at_end > eroded_at_save,
        "elements erode before and after the checkpoint");

  // B: resumed from A's checkpoint on the same ranks.
  auto              b      = run.create_solver(MPI_COMM_WORLD);
  const std::string caller = b->resume(Solver::find_checkpoint("restart_a"));
  check(caller == "caller state\nline 2\n", "the caller's state comes back verbatim");
  check(b->get_step() == checkpoint_step, "resumed at the checkpoint's step");
  const History resumed = advance(*b);
  const double  worst   = worst_difference(reference, resumed, false);
  check(worst <= 1e-12, "resumed run reproduces every time-history column to 1e-12 relative (" +
                          std::string(worst == 0 ? "bitwise" : "worst " + fmt(worst, 2)) + ")");
  check(b->n_eroded() == eroded_at_end, "same eroded elements at the end");

  {
    // The same with fully integrated hexahedra: eight stress points per
    // element, saved and migrated with it.
    const Collision::Run full = testing::eroding_sphere(R"(
      subsection Bodies
        subsection iceberg
          set Element technology = fully integrated hexahedron
        end
      end)");
    auto          a_full    = full.make_solver(MPI_COMM_WORLD);
    const History reference_full = advance(*a_full, "restart_full");
    check(reference_full[checkpoint_step / 5 - 1][19] > 0 && a_full->n_eroded() > reference_full[checkpoint_step / 5 - 1][19],
          "fully integrated hexahedra: elements erode before and after the checkpoint");
    auto b_full = full.create_solver(MPI_COMM_WORLD);
    b_full->resume(Solver::find_checkpoint("restart_full"));
    const double worst_full = worst_difference(reference_full, advance(*b_full), false);
    check(worst_full <= 1e-12, "fully integrated hexahedra: the resumed run reproduces every column to 1e-12 (" +
                                 std::string(worst_full == 0 ? "bitwise" : "worst " + fmt(worst_full, 2)) + ")");
    check(b_full->n_eroded() == a_full->n_eroded(), "fully integrated hexahedra: same eroded elements at the end");
  }

  if (n_ranks == 2)
    {
      // A 1-rank run with its own checkpoint, on rank 0 alone; there also
      // the 2-rank checkpoint on 1 rank.
      const auto serial = testing::on_rank_zero_alone([&](const MPI_Comm alone) {
        auto          s = run.make_solver(alone);
        const History h = advance(*s, "restart_serial");
        auto          c = run.create_solver(alone);
        c->resume(Solver::find_checkpoint("restart_a"));
        const double d = worst_difference(reference, advance(*c), true);
        check(d <= 1e-6, "2-rank checkpoint resumed on 1 rank agrees within 1e-6 (" +
                           std::string(d < 1e-9 ? "< 1e-9" : fmt(d, 2)) + ")");
        return h;
      });
      MPI_Barrier(MPI_COMM_WORLD);
      // The 1-rank checkpoint on 2 ranks.
      auto d = run.create_solver(MPI_COMM_WORLD);
      d->resume(Solver::find_checkpoint("restart_serial"));
      const History two   = advance(*d);
      double        worst = 0;
      if (rank == 0)
        worst = worst_difference(*serial, two, true);
      worst = dealii::Utilities::MPI::broadcast(MPI_COMM_WORLD, worst, 0);
      check(worst <= 1e-6, "1-rank checkpoint resumed on 2 ranks agrees within 1e-6 (" +
                             std::string(worst < 1e-9 ? "< 1e-9" : fmt(worst, 2)) + ")");
    }
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0)
    {
      std::filesystem::remove_all("restart_a");
      std::filesystem::remove_all("restart_full");
      std::filesystem::remove_all("restart_serial");
      return testing::finish();
    }
  return 0;
}
