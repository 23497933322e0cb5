#include <ice_impact/solver/nodal_state.h>

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    namespace
    {
      /** Owned and ghost entries of @p v. */
      std::size_t
      n_local_entries(const VectorType &v)
      {
        return v.locally_owned_size() + v.get_partitioner()->n_ghost_indices();
      }
    } // namespace


    void
    NodalState::reinit(const dealii::IndexSet &owned, const dealii::IndexSet &relevant, const MPI_Comm communicator,
                       const std::vector<VectorType *> &more)
    {
      std::vector<VectorType *> vectors = {&reference_position, &displacement, &velocity, &force,
                                           &mass,               &reaction,     &damping_force};
      vectors.insert(vectors.end(), more.begin(), more.end());
      for (VectorType *v : vectors)
        if (owned.size() > 0)
          v->reinit(owned, relevant, communicator);
        else // every element eroded; deal.II cannot partition an empty index space
          v->reinit(owned, communicator);
    }


    void
    NodalState::lump_mass(const ElementArrays &elements)
    {
      mass = 0;
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          const double m = elements.density[e] * elements.reference_volume[e] / 8.;
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              mass.local_element(elements.nodes[e][I] + c) += m;
        }
      mass.compress(dealii::VectorOperation::add);
    }


    void
    NodalState::update_displacements(const double time_step)
    {
      const auto    n = n_local_entries(displacement);
      double *      u = displacement.begin();
      const double *v = velocity.begin();
      for (unsigned int i = 0; i < n; ++i)
        u[i] += time_step * v[i];
    }


    void
    NodalState::zero_forces()
    {
      std::fill(force.begin(), force.begin() + n_local_entries(force), 0.);
    }


    void
    NodalState::start_force_exchange()
    {
      force.compress_start(0, dealii::VectorOperation::add);
    }


    void
    NodalState::finish_force_exchange()
    {
      force.compress_finish(dealii::VectorOperation::add);
    }


    double
    NodalState::update_velocities(const double mean_time_step, int &not_finite)
    {
      // With the trapezoidal work terms, the kinetic energy at the integer
      // step ½ m v^{n+½}·v^{n+3/2} makes the discrete energy of the
      // central-difference scheme exactly conserved for linear forces.
      double *      v       = velocity.begin();
      const double *f       = force.begin();
      const double *m       = mass.begin();
      double        kinetic = 0;
      for (unsigned int i = 0; i < velocity.locally_owned_size(); ++i)
        {
          if (m[i] == 0)
            {
              v[i] = 0;
              continue;
            }
          const double v_old = v[i];
          v[i] += mean_time_step * f[i] / m[i];
          kinetic += 0.5 * m[i] * v_old * v[i];
          if (!std::isfinite(v[i]))
            not_finite = i;
        }
      return kinetic;
    }


    void
    NodalState::exchange_velocities()
    {
      velocity.update_ghost_values();
    }


    double
    NodalState::lumped_kinetic_energy() const
    {
      double ke = 0;
      for (unsigned int i = 0; i < velocity.locally_owned_size(); ++i)
        ke += 0.5 * mass.local_element(i) * velocity.local_element(i) * velocity.local_element(i);
      return ke;
    }


    NodalView
    NodalState::view()
    {
      return {reference_position.begin(), displacement.begin(), velocity.begin(), force.begin()};
    }


    std::vector<VectorType *>
    NodalState::carried_by_cells()
    {
      return {&displacement, &velocity, &reaction, &damping_force};
    }
  } // namespace Solver
} // namespace IceImpact
