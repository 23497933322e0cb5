// The division of the cells among the ranks (doc/formulation.md, "Mesh and
// partition").

#include <deal.II/base/mpi.templates.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <ice_impact/solver/cell_partition.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace IceImpact
{
  namespace Solver
  {
    namespace CellPartition
    {
      using namespace dealii;

      std::vector<unsigned int>
      locality_order(const Triangulation<3> &mesh)
      {
        DynamicSparsityPattern connectivity;
        GridTools::get_vertex_connectivity_of_cells(mesh, connectivity);
        std::vector<types::global_dof_index> order(mesh.n_active_cells());
        SparsityTools::reorder_hierarchical(connectivity, order);
        return {order.begin(), order.end()};
      }


      void
      create_distributed(Triangulation<3> &                           mesh,
                         const std::vector<unsigned int> &            position,
                         const std::vector<unsigned int> &            counts,
                         parallel::fullydistributed::Triangulation<3> &triangulation)
      {
        AssertThrow(position.size() == mesh.n_active_cells() &&
                      counts.size() == Utilities::MPI::n_mpi_processes(
                                         triangulation.get_communicator()) &&
                      std::accumulate(counts.begin(), counts.end(), 0u) == position.size(),
                    ExcInternalError());
        std::vector<unsigned int> end(counts.size());
        std::partial_sum(counts.begin(), counts.end(), end.begin());
        for (const auto &cell : mesh.active_cell_iterators())
          cell->set_subdomain_id(
            std::upper_bound(end.begin(), end.end(), position[cell->active_cell_index()]) -
            end.begin());
        triangulation.create_triangulation(
          TriangulationDescription::Utilities::create_description_from_triangulation(
            mesh, triangulation.get_communicator()));
      }


      namespace
      {
        /**
         * The rank whose range holds a cell whose prefix sum, itself
         * included, is @p through: r with r W / P < through <= (r + 1) W / P.
         */
        unsigned int
        owner_at(const double through, const double total, const unsigned int n_ranks)
        {
          const double r = std::ceil(through * n_ranks / total) - 1;
          return std::clamp(r, 0., n_ranks - 1.);
        }
      } // namespace


      std::vector<unsigned int>
      weighted_counts(const std::vector<double> &weights_in_order, const unsigned int n_ranks)
      {
        const double total = std::accumulate(weights_in_order.begin(), weights_in_order.end(), 0.);
        std::vector<unsigned int> counts(n_ranks, 0);
        double                    through = 0;
        for (const double w : weights_in_order)
          {
            through += w;
            ++counts[owner_at(through, total, n_ranks)];
          }
        return counts;
      }


      std::vector<unsigned int>
      weighted_owners(const std::vector<double> &weights_in_order, const MPI_Comm communicator)
      {
        const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(communicator);
        double             local   = std::accumulate(weights_in_order.begin(), weights_in_order.end(), 0.);
        double             through = 0; // first: the weights on the ranks before
        const int ierr = MPI_Exscan(&local, &through, 1, MPI_DOUBLE, MPI_SUM, communicator);
        AssertThrowMPI(ierr);
        if (Utilities::MPI::this_mpi_process(communicator) == 0)
          through = 0; // MPI_Exscan leaves rank 0's result undefined
        const double total = Utilities::MPI::sum(local, communicator);
        std::vector<unsigned int> owners(weights_in_order.size());
        for (unsigned int k = 0; k < owners.size(); ++k)
          {
            through += weights_in_order[k];
            owners[k] = owner_at(through, total, n_ranks);
          }
        return owners;
      }


      void
      migrate(parallel::fullydistributed::Triangulation<3> &triangulation,
              const std::vector<unsigned int> &             new_owner,
              const std::function<std::vector<char>(const Triangulation<3>::active_cell_iterator &)>
                &pack,
              const std::function<void(const Triangulation<3>::active_cell_iterator &,
                                       std::vector<char> &&)> &unpack)
      {
        const MPI_Comm     communicator = triangulation.get_communicator();
        const unsigned int rank         = Utilities::MPI::this_mpi_process(communicator);
        using Records = std::vector<std::pair<types::coarse_cell_id, std::vector<char>>>;
        std::map<unsigned int, Records> outgoing;
        std::unordered_map<types::coarse_cell_id, std::vector<char>> arrived;
        LinearAlgebra::distributed::Vector<double> owners(
          triangulation.global_active_cell_index_partitioner().lock());
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const unsigned int owner = new_owner[cell->active_cell_index()];
              owners[cell->global_active_cell_index()] = owner;
              const types::coarse_cell_id id = cell->id().get_coarse_cell_id();
              if (owner == rank)
                arrived.emplace(id, pack(cell));
              else
                outgoing[owner].emplace_back(id, pack(cell));
            }
        for (auto &[from, records] : Utilities::MPI::some_to_some(communicator, outgoing))
          for (auto &[id, bytes] : records)
            arrived.emplace(id, std::move(bytes));
        outgoing.clear();
        owners.update_ghost_values();

        // What parallel::fullydistributed::Triangulation::repartition()
        // does, with the coarse cells sorted by id in between.
        auto description =
          TriangulationDescription::Utilities::create_description_from_triangulation(triangulation,
                                                                                     owners);
        std::vector<unsigned int> order(description.coarse_cells.size());
        std::iota(order.begin(), order.end(), 0u);
        std::sort(order.begin(), order.end(), [&](const unsigned int a, const unsigned int b) {
          return description.coarse_cell_index_to_coarse_cell_id[a] <
                 description.coarse_cell_index_to_coarse_cell_id[b];
        });
        std::vector<CellData<3>>           cells;
        std::vector<types::coarse_cell_id> ids;
        for (const unsigned int k : order)
          {
            cells.push_back(description.coarse_cells[k]);
            ids.push_back(description.coarse_cell_index_to_coarse_cell_id[k]);
          }
        description.coarse_cells                         = std::move(cells);
        description.coarse_cell_index_to_coarse_cell_id = std::move(ids);
        triangulation.clear();
        triangulation.create_triangulation(description);
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const auto record = arrived.find(cell->id().get_coarse_cell_id());
              AssertThrow(record != arrived.end(), ExcInternalError());
              unpack(cell, std::move(record->second));
            }
      }
    } // namespace CellPartition
  }   // namespace Solver
} // namespace IceImpact
