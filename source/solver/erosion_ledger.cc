#include <deal.II/base/mpi.h>

#include <ice_impact/solver/erosion_ledger.h>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    bool
    ErosionLedger::removal_due(const MPI_Comm communicator)
    {
      if (++steps_since_removal < interval)
        return false;
      steps_since_removal = 0;
      return Utilities::MPI::sum(failed_not_removed, communicator) > 0;
    }


    bool
    ErosionLedger::rebalance_due(const double work, const MPI_Comm communicator) const
    {
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
      return repartition && n_ranks > 1 &&
             Utilities::MPI::max(work, communicator) >
               (1 + repartition_imbalance) * Utilities::MPI::sum(work, communicator) / n_ranks;
    }


    std::vector<std::pair<std::string, double>>
    ErosionLedger::scalars() const
    {
      return {{"steps_since_removal", steps_since_removal},
              {"total_eroded", total_eroded},
              {"body_eroded", body_eroded}};
    }


    void
    ErosionLedger::save_shares(std::vector<double> &shares) const
    {
      shares.push_back(mass_eroded);
      shares.push_back(failed_not_removed);
      shares.push_back(failed_in_tension);
    }


    void
    ErosionLedger::restore_shares(const std::vector<double> &shares, unsigned int &i)
    {
      mass_eroded        = shares.at(i++);
      failed_not_removed = shares.at(i++);
      failed_in_tension  = shares.at(i++);
    }
  } // namespace Solver
} // namespace IceImpact
