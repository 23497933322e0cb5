#include <deal.II/base/mpi.h>

#include <ice_impact/solver/energy_account.h>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    void
    EnergyAccount::reset(const unsigned int n_parts, const unsigned int n_interfaces)
    {
      local           = EnergyBalance();
      kinetic_product = 0;
      part_eroded_internal.assign(n_parts, 0.);
      interface_work.assign(n_interfaces, 0.);
    }


    void
    EnergyAccount::start(const double initial_kinetic)
    {
      local.initial_kinetic = initial_kinetic;
      kinetic_product       = initial_kinetic;
    }


    double
    EnergyAccount::global_kinetic(const MPI_Comm communicator) const
    {
      return Utilities::MPI::sum(kinetic_product, communicator);
    }


    EnergyBalance
    EnergyAccount::global(const ElementArrays &elements, const MPI_Comm communicator) const
    {
      double plastic = 0, internal = 0;
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          if (elements.states[e].failed)
            continue;
          plastic += elements.plastic_energy[e];
          internal += elements.internal_energy[e];
        }
      EnergyBalance result;
      result.kinetic = Utilities::MPI::sum(kinetic_product, communicator);
      result.plastic = Utilities::MPI::sum(plastic, communicator);
      result.elastic = Utilities::MPI::sum(internal, communicator) - result.plastic;
      for (const double w : interface_work)
        result.contact += Utilities::MPI::sum(w, communicator);
      result.hourglass       = Utilities::MPI::sum(local.hourglass, communicator);
      result.bulk_viscosity  = Utilities::MPI::sum(local.bulk_viscosity, communicator);
      result.damping         = Utilities::MPI::sum(local.damping, communicator);
      result.external_work   = Utilities::MPI::sum(local.external_work, communicator);
      result.eroded_kinetic  = Utilities::MPI::sum(local.eroded_kinetic, communicator);
      result.eroded_internal = Utilities::MPI::sum(local.eroded_internal, communicator);
      result.initial_kinetic = Utilities::MPI::sum(local.initial_kinetic, communicator);
      return result;
    }


    std::vector<double>
    EnergyAccount::interface_energies(const MPI_Comm communicator) const
    {
      std::vector<double> energies;
      for (const double w : interface_work)
        energies.push_back(Utilities::MPI::sum(w, communicator));
      return energies;
    }


    std::vector<double *>
    EnergyAccount::terms()
    {
      std::vector<double *> all = {&local.kinetic,         &local.elastic,        &local.plastic,
                                   &local.contact,         &local.hourglass,      &local.bulk_viscosity,
                                   &local.external_work,   &local.eroded_kinetic, &local.eroded_internal,
                                   &local.initial_kinetic, &local.damping,        &kinetic_product};
      for (double &x : part_eroded_internal)
        all.push_back(&x);
      for (double &x : interface_work)
        all.push_back(&x);
      return all;
    }
  } // namespace Solver
} // namespace IceImpact
