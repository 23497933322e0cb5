#pragma once

// The serial reference of a test run on all ranks of MPI_COMM_WORLD: the
// same run on rank 0 alone, and the comparison of two sampled histories.

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

namespace testing
{
  /**
   * @p run(communicator) on a communicator of rank 0 alone (collective
   * over MPI_COMM_WORLD): its result on rank 0, nothing on the others.
   */
  template <typename Run>
  std::optional<std::invoke_result_t<Run &, MPI_Comm>>
  on_rank_zero_alone(Run &&run)
  {
    const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    MPI_Comm           alone;
    MPI_Comm_split(MPI_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &alone);
    if (rank != 0)
      return std::nullopt;
    auto result = run(alone);
    MPI_Comm_free(&alone);
    return result;
  }

  /**
   * max_k |sample_k - reference_k| over the first @p compared samples (all
   * by default), relative to the peak |reference_k| over all samples;
   * infinite if the histories differ in length or the reference is zero.
   */
  inline double
  worst_relative_to_peak(const std::vector<double> &sample,
                         const std::vector<double> &reference,
                         const std::size_t          compared = std::numeric_limits<std::size_t>::max())
  {
    double peak = 0, worst = 0;
    for (const double r : reference)
      peak = std::max(peak, std::abs(r));
    if (sample.size() != reference.size() || peak == 0)
      return std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < std::min(compared, reference.size()); ++k)
      worst = std::max(worst, std::abs(sample[k] - reference[k]));
    return worst / peak;
  }
} // namespace testing
