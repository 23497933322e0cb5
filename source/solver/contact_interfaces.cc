#include <ice_impact/solver/contact_interfaces.h>

namespace IceImpact
{
  namespace Solver
  {
    ContactInterfaces::ContactInterfaces(std::vector<std::shared_ptr<Contact::Interface>> interfaces)
      : interfaces(std::move(interfaces))
      , histories(this->interfaces.size())
    {}


    std::vector<VectorType *>
    ContactInterfaces::nodal_vectors()
    {
      std::vector<VectorType *> vectors;
      for (Contact::NodalHistory &h : histories)
        {
          vectors.push_back(&h.force);
          vectors.push_back(&h.state);
        }
      return vectors;
    }


    void
    ContactInterfaces::setup(const Contact::SolverView &view, const bool initial)
    {
      for (const auto &interface : interfaces)
        interface->setup(view, initial);
    }


    void
    ContactInterfaces::add_forces(const Contact::Step &step, VectorType &force, EnergyAccount &energy,
                                  double &rigid_partner_work)
    {
      for (unsigned int k = 0; k < interfaces.size(); ++k)
        {
          const auto totals = interfaces[k]->compute_forces(step, histories[k], force);
          energy.book_interface_work(k, totals.contact_work);
          rigid_partner_work += totals.plate_work;
        }
    }


    void
    ContactInterfaces::correct_velocities(const Contact::Step &step, const double dt_new, const double dt_mean,
                                          NodalState &nodal, EnergyAccount &energy, double &kinetic,
                                          double &rigid_partner_work)
    {
      for (unsigned int k = 0; k < interfaces.size(); ++k)
        {
          double     correction = 0;
          const auto totals     = interfaces[k]->correct_velocities(step, dt_new, dt_mean, nodal.force, nodal.velocity,
                                                                histories[k], correction);
          kinetic += correction;
          energy.book_interface_work(k, totals.contact_work);
          rigid_partner_work += totals.plate_work;
        }
    }


    Contact::ContactReport
    ContactInterfaces::report(const unsigned int k, const double time, const bool with_areas) const
    {
      return interfaces[k]->report(time, histories[k], with_areas);
    }


    Contact::ContactReport
    ContactInterfaces::load_report(const double time, const bool with_areas) const
    {
      for (unsigned int k = 0; k < interfaces.size(); ++k)
        if (interfaces[k]->reports_load())
          return report(k, time, with_areas);
      return {};
    }


    void
    ContactInterfaces::save_states(std::vector<std::vector<double>> &global, std::vector<double> &local,
                                   std::vector<double> &local_sizes) const
    {
      global.assign(interfaces.size(), {});
      local_sizes.clear();
      for (unsigned int k = 0; k < interfaces.size(); ++k)
        {
          std::vector<double> interface_local;
          interfaces[k]->save_state(global[k], interface_local);
          local_sizes.push_back(interface_local.size());
          local.insert(local.end(), interface_local.begin(), interface_local.end());
        }
    }


    void
    ContactInterfaces::load_states(const Contact::SolverView &view, const std::vector<std::vector<double>> &global,
                                   const std::vector<double> &local, unsigned int &i,
                                   const std::vector<double> &local_sizes)
    {
      for (unsigned int k = 0; k < interfaces.size(); ++k)
        {
          const unsigned int        n = local_sizes.at(k);
          const std::vector<double> interface_local(local.begin() + i, local.begin() + i + n);
          i += n;
          interfaces[k]->setup(view, false);
          interfaces[k]->load_state(global[k], interface_local);
        }
    }
  } // namespace Solver
} // namespace IceImpact
