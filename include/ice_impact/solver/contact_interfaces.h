#pragma once

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/solver/energy_account.h>
#include <ice_impact/solver/nodal_state.h>

#include <memory>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The run's contact interfaces ('Contact/Interfaces', in that order)
     * with each one's nodal history: its forces of the last step and its own
     * nodal state, vectors laid out with the nodal state and carried with
     * the cells. The solver calls them through this one part at the two
     * places of the step where contact acts (doc/formulation.md, "Contact"):
     * the penalty forces at u^{n+1} and the constraint corrections of
     * v^{n+3/2}; each interface's work goes to its energy term.
     */
    class ContactInterfaces
    {
    public:
      explicit ContactInterfaces(std::vector<std::shared_ptr<Contact::Interface>> interfaces);

      unsigned int
      size() const
      {
        return interfaces.size();
      }

      const std::vector<std::shared_ptr<Contact::Interface>> &
      list() const
      {
        return interfaces;
      }

      /** Nodal forces of interface @p k in the last step (owned entries). */
      const VectorType &
      force(const unsigned int k) const
      {
        return histories[k].force;
      }

      /** Each interface's two nodal vectors, to be laid out and carried with the cells. */
      std::vector<VectorType *>
      nodal_vectors();

      /** Every interface takes the solver's current @p view (@p initial at t = 0, else after a removal). */
      void
      setup(const Contact::SolverView &view, const bool initial);

      /**
       * Add the penalty forces at u^{n+1} to @p force, interface by
       * interface; each one's work to @p energy, the work of moving rigid
       * partners to @p rigid_partner_work.
       */
      void
      add_forces(const Contact::Step &step, VectorType &force, EnergyAccount &energy, double &rigid_partner_work);

      /**
       * The constraint contact on the updated velocities of @p nodal over
       * @p dt_new (@p dt_mean the mean step); the kinetic energy product
       * @p kinetic corrected, the work booked as by add_forces().
       */
      void
      correct_velocities(const Contact::Step &step, const double dt_new, const double dt_mean, NodalState &nodal,
                         EnergyAccount &energy, double &kinetic, double &rigid_partner_work);

      /** Report of interface @p k at @p time (collective). */
      Contact::ContactReport
      report(const unsigned int k, const double time, const bool with_areas) const;

      /** The report of the interface that reports the load on the struck body (the rigid plate), or an empty one. */
      Contact::ContactReport
      load_report(const double time, const bool with_areas) const;

      /**
       * What a checkpoint keeps of each interface: its @p global values, and
       * its local ones appended to @p local with their counts in
       * @p local_sizes.
       */
      void
      save_states(std::vector<std::vector<double>> &global, std::vector<double> &local,
                  std::vector<double> &local_sizes) const;

      /**
       * The inverse of save_states(), the local values read from @p local
       * from entry @p i on (advanced past them); every interface is set up on
       * @p view first.
       */
      void
      load_states(const Contact::SolverView &view, const std::vector<std::vector<double>> &global,
                  const std::vector<double> &local, unsigned int &i, const std::vector<double> &local_sizes);

    private:
      std::vector<std::shared_ptr<Contact::Interface>> interfaces;
      std::vector<Contact::NodalHistory>               histories;
    };
  } // namespace Solver
} // namespace IceImpact
