// What ExplicitSolver reports of its state: the energy account
// (doc/formulation.md, "Energy account"), per part, body and probe, the
// contact load and the masses (all collective).

#include <deal.II/base/mpi.h>

#include <ice_impact/solver/explicit_solver.h>

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    double
    ExplicitSolver::local_kinetic_energy() const
    {
      return nodal.lumped_kinetic_energy() + mass_scaling.kinetic_energy(nodal.velocity);
    }


    EnergyBalance
    ExplicitSolver::energies() const
    {
      return energy.global(elements, communicator);
    }


    std::vector<PartEnergy>
    ExplicitSolver::part_energies() const
    {
      std::vector<double> local(3 * parts.size(), 0.);
      for (const ElementSet &set : element_sets)
        for (unsigned int e = set.begin; e < set.end; ++e)
          if (!elements.states[e].failed)
            {
              local[3 * set.part] += elements.internal_energy[e];
              local[3 * set.part + 1] += elements.plastic_energy[e];
            }
      for (unsigned int p = 0; p < parts.size(); ++p)
        local[3 * p + 2] = energy.part_eroded(p);
      std::vector<double> global(local.size());
      Utilities::MPI::sum(local, communicator, global);
      std::vector<PartEnergy> result(parts.size());
      for (unsigned int p = 0; p < parts.size(); ++p)
        result[p] = {global[3 * p], global[3 * p + 1], global[3 * p + 2]};
      return result;
    }


    std::vector<BodyMotion>
    ExplicitSolver::body_motions() const
    {
      return node_sets.body_motions(nodal, bodies.size(), communicator);
    }


    std::vector<ProbeMotion>
    ExplicitSolver::probe_motions() const
    {
      return node_sets.probe_motions(nodal, bodies, communicator);
    }


    unsigned int
    ExplicitSolver::n_active_elements() const
    {
      unsigned int active = 0;
      for (const auto &state : elements.states)
        active += !state.failed;
      return Utilities::MPI::sum(active, communicator);
    }


    double
    ExplicitSolver::total_mass() const
    {
      double m = 0;
      for (unsigned int i = 0; i < nodal.mass.locally_owned_size(); i += 3)
        m += nodal.mass.local_element(i);
      return Utilities::MPI::sum(m, communicator);
    }


    std::vector<double>
    ExplicitSolver::interface_energies() const
    {
      return energy.interface_energies(communicator);
    }


    ContactReport
    ExplicitSolver::interface_report(const unsigned int k, const bool with_areas) const
    {
      return contacts.report(k, current_time, with_areas);
    }


    ContactReport
    ExplicitSolver::contact_report(const bool with_areas) const
    {
      return contacts.load_report(current_time, with_areas);
    }


    Tensor<1, 3>
    ExplicitSolver::driven_reaction() const
    {
      const Tensor<1, 3> local = loads.local_driven_reaction(nodal);
      Tensor<1, 3> total;
      for (unsigned int c = 0; c < 3; ++c)
        total[c] = Utilities::MPI::sum(local[c], communicator);
      return total;
    }


    unsigned int
    ExplicitSolver::n_failed_in_tension() const
    {
      return Utilities::MPI::sum(erosion.local_failed_in_tension(), communicator);
    }


    double
    ExplicitSolver::added_mass() const
    {
      double m = 0;
      for (unsigned int e = 0; e < elements.size(); ++e)
        if (!elements.states[e].failed)
          m += 8 * (elements.pair_mass[e][0] + elements.pair_mass[e][1] + elements.pair_mass[e][2]);
      return Utilities::MPI::sum(m, communicator);
    }


    double
    ExplicitSolver::shell_mass() const
    {
      double m = 0;
      for (const ElementSet &set : element_sets)
        if (set.technology->has_thickness_modes())
          for (unsigned int e = set.begin; e < set.end; ++e)
            if (!elements.states[e].failed)
              m += elements.density[e] * elements.reference_volume[e];
      return Utilities::MPI::sum(m, communicator);
    }


    double
    ExplicitSolver::eroded_mass() const
    {
      return Utilities::MPI::sum(erosion.local_eroded_mass(), communicator);
    }
  } // namespace Solver
} // namespace IceImpact
