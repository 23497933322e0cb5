// Selective mass scaling of a group of fibres that spans the ranks beyond
// their ghost layers (doc/formulation.md, "Selective mass scaling"): a
// chain of 12 nodes, each linked to the next by a fibre of its own "cell",
// the cells split between the ranks and each rank seeing its own cells and
// the one ghost cell next to them, as a mesh's ghost layer gives it. One
// component of a node is prescribed. Reference: M_s a = f solved for the
// whole chain here, serially, with dense elimination -- the effective force
// f - (M_s - M) a on every DoF within 1e-12 of max |f|, and the added
// kinetic energy ½ Σ β |v_i - v_j|² counted once over the ranks. Run on 1
// and 2 ranks; on 2 neither rank sees the whole chain.

#include <deal.II/base/mpi.h>
#include <deal.II/base/partitioner.h>

#include <ice_impact/solver/selective_mass_scaling.h>

#include <cmath>
#include <memory>
#include <vector>

#include "tests.h"

using namespace dealii;
using IceImpact::Solver::SelectiveMassScaling;
using testing::check;

namespace
{
  constexpr unsigned int n_nodes = 12;
  double mass_of(const unsigned int k) { return 1 + 0.25 * k; }
  double beta_of(const unsigned int cell) { return 5 + cell; }
  double force_of(const unsigned int k, const unsigned int c) { return 10 * std::sin(1. + k + 3 * c); }
  double velocity_of(const unsigned int k, const unsigned int c) { return 0.1 * std::cos(1. * k + c); }
  constexpr unsigned int prescribed_node = 7, prescribed_component = 1;
  constexpr double       prescribed_velocity = 0.3, dt = 1e-3;

  /** a of the whole chain, component c, serially: M_s a = f, prescribed a fixed. */
  std::vector<double>
  reference_acceleration(const unsigned int c)
  {
    std::vector<std::vector<double>> A(n_nodes, std::vector<double>(n_nodes, 0.));
    std::vector<double>              b(n_nodes);
    for (unsigned int k = 0; k < n_nodes; ++k)
      {
        A[k][k] = mass_of(k);
        b[k]    = force_of(k, c);
      }
    for (unsigned int cell = 0; cell + 1 < n_nodes; ++cell)
      {
        const double beta = beta_of(cell);
        A[cell][cell] += beta;
        A[cell + 1][cell + 1] += beta;
        A[cell][cell + 1] -= beta;
        A[cell + 1][cell] -= beta;
      }
    if (c == prescribed_component)
      {
        const unsigned int p = prescribed_node;
        const double       a = (prescribed_velocity - velocity_of(p, c)) / dt;
        for (unsigned int r = 0; r < n_nodes; ++r)
          {
            b[r] -= A[r][p] * a;
            A[r][p] = A[p][r] = 0;
          }
        A[p][p] = 1;
        b[p]    = a;
      }
    for (unsigned int k = 0; k < n_nodes; ++k)
      for (unsigned int r = k + 1; r < n_nodes; ++r)
        {
          const double factor = A[r][k] / A[k][k];
          for (unsigned int q = k; q < n_nodes; ++q)
            A[r][q] -= factor * A[k][q];
          b[r] -= factor * b[k];
        }
    for (unsigned int k = n_nodes; k-- > 0;)
      {
        for (unsigned int q = k + 1; q < n_nodes; ++q)
          b[k] -= A[k][q] * b[q];
        b[k] /= A[k][k];
      }
    return b;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm    = MPI_COMM_WORLD;
  const unsigned int               rank    = Utilities::MPI::this_mpi_process(comm);
  const unsigned int               n_ranks = Utilities::MPI::n_mpi_processes(comm);

  // Nodes [first, last) are owned here; cell k (nodes k, k + 1) belongs to
  // the owner of node k; the ghost cells are the others touching a node of
  // an owned cell.
  const unsigned int first = rank * n_nodes / n_ranks, last = (rank + 1) * n_nodes / n_ranks;
  const auto         owner = [&](const unsigned int k) {
    unsigned int r = 0;
    while ((r + 1) * n_nodes / n_ranks <= k)
      ++r;
    return r;
  };
  std::vector<SelectiveMassScaling::Pair> owned_pairs, ghost_pairs;
  IndexSet                                owned(3 * n_nodes), relevant(3 * n_nodes);
  owned.add_range(3 * first, 3 * last);
  for (unsigned int cell = 0; cell + 1 < n_nodes; ++cell)
    {
      const bool mine  = owner(cell) == rank;
      const bool ghost = !mine && ((cell + 2 < n_nodes && owner(cell + 1) == rank) ||
                                   (cell > 0 && owner(cell - 1) == rank));
      if (mine || ghost)
        {
          (mine ? owned_pairs : ghost_pairs).push_back({3 * cell, 3 * (cell + 1), beta_of(cell)});
          relevant.add_range(3 * cell, 3 * cell + 6);
        }
    }
  relevant.add_indices(owned);
  check(n_ranks == 1 || Utilities::MPI::min(relevant.n_elements(), comm) < 3 * n_nodes,
        "on several ranks no rank sees the whole chain");

  const auto partitioner = std::make_shared<Utilities::MPI::Partitioner>(owned, relevant, comm);
  SelectiveMassScaling::VectorType mass(partitioner), force(partitioner), velocity(partitioner);
  std::vector<std::pair<unsigned int, double>> prescribed;
  for (unsigned int k = first; k < last; ++k)
    for (unsigned int c = 0; c < 3; ++c)
      {
        const unsigned int i = partitioner->global_to_local(3 * k + c);
        mass.local_element(i)     = mass_of(k);
        force.local_element(i)    = force_of(k, c);
        velocity.local_element(i) = velocity_of(k, c);
        if (k == prescribed_node && c == prescribed_component)
          prescribed.emplace_back(i, prescribed_velocity);
      }
  velocity.update_ghost_values();

  SelectiveMassScaling scaling;
  scaling.reinit(owned_pairs, ghost_pairs, prescribed, mass);
  scaling.effective_force(force, velocity, dt);

  double worst = 0, largest_force = 0;
  for (unsigned int c = 0; c < 3; ++c)
    {
      const std::vector<double> a = reference_acceleration(c);
      for (unsigned int k = first; k < last; ++k)
        {
          // f - (M_s - M) a with the reference a.
          double expected = force_of(k, c);
          if (k > 0)
            expected -= beta_of(k - 1) * (a[k] - a[k - 1]);
          if (k + 1 < n_nodes)
            expected -= beta_of(k) * (a[k] - a[k + 1]);
          largest_force = std::max(largest_force, std::abs(force_of(k, c)));
          worst = std::max(worst, std::abs(force.local_element(partitioner->global_to_local(3 * k + c)) -
                                           expected));
        }
    }
  worst         = Utilities::MPI::max(worst, comm);
  largest_force = Utilities::MPI::max(largest_force, comm);
  check(worst <= 1e-12 * largest_force,
        "the effective force f - (M_s - M) a equals the serial solve of the whole chain on every "
        "DoF (1e-12 of max |f|)");

  double kinetic = 0;
  for (unsigned int cell = 0; cell + 1 < n_nodes; ++cell)
    for (unsigned int c = 0; c < 3; ++c)
      kinetic += 0.5 * beta_of(cell) * std::pow(velocity_of(cell, c) - velocity_of(cell + 1, c), 2);
  const double counted = Utilities::MPI::sum(scaling.kinetic_energy(velocity), comm);
  check(std::abs(counted - kinetic) <= 1e-12 * kinetic,
        "the added kinetic energy is counted once over the ranks");
  return rank == 0 ? testing::finish() : 0;
}
