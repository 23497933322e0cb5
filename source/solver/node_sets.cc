#include <deal.II/base/mpi.h>

#include <ice_impact/solver/node_sets.h>

#include <cmath>
#include <limits>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    void
    NodeSets::build(const DistributedMesh &mesh, const std::vector<Body> &bodies, const std::vector<Part> &parts,
                    const NodalState &nodal, NodalLoads &loads)
    {
      probes.clear();
      for (unsigned int b = 0; b < bodies.size(); ++b)
        for (unsigned int k = 0; k < bodies[b].probes.size(); ++k)
          probes.push_back({b, k, {}});
      loads.clear_prescribed();
      owned.clear();
      owned_body.clear();
      std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
      std::vector<bool>                    seen(mesh.triangulation.n_vertices(), false);
      const auto &                         partitioner = *nodal.displacement.get_partitioner();
      for (const auto &cell : mesh.dof_handler.active_cell_iterators())
        if (!cell->is_artificial() && mesh.has_element[cell->active_cell_index()])
          {
            cell->get_dof_indices(dofs);
            for (const unsigned int v : cell->vertex_indices())
              {
                const unsigned int vertex = cell->vertex_index(v);
                if (seen[vertex] || !partitioner.in_local_range(dofs[3 * v]))
                  continue;
                seen[vertex]            = true;
                const unsigned int node = partitioner.global_to_local(dofs[3 * v]);
                const unsigned int b    = parts[cell->material_id()].body;
                const Point<3> &   x    = cell->vertex(v);
                owned.push_back(node);
                owned_body.push_back(b);
                loads.add_prescribed(bodies[b], node, x, mesh.vertex_boundary_ids[vertex], mesh.length_scale);
                for (ProbeNodes &probe : probes)
                  {
                    const Probe &p = bodies[probe.body].probes[probe.probe];
                    if (probe.body == b && !p.nearest &&
                        p.nodes.selects(x, mesh.vertex_boundary_ids[vertex], mesh.length_scale))
                      probe.nodes.push_back(node);
                  }
              }
          }
      find_nearest_nodes(bodies, nodal.reference_position, mesh.communicator);
    }


    void
    NodeSets::find_nearest_nodes(const std::vector<Body> &bodies, const VectorType &reference_position,
                                 const MPI_Comm communicator)
    {
      const unsigned int rank = Utilities::MPI::this_mpi_process(communicator);
      for (ProbeNodes &probe : probes)
        {
          const Probe &p = bodies[probe.body].probes[probe.probe];
          if (!p.nearest)
            continue;
          double       closest = std::numeric_limits<double>::infinity();
          unsigned int best    = 0;
          for (unsigned int k = 0; k < owned.size(); ++k)
            if (owned_body[k] == probe.body)
              {
                const unsigned int i = owned[k];
                const VectorType & R = reference_position;
                const Point<3>     X(R.local_element(i), R.local_element(i + 1), R.local_element(i + 2));
                if (X.distance(p.point) < closest)
                  {
                    closest = X.distance(p.point);
                    best    = i;
                  }
              }
          const double       global  = Utilities::MPI::min(closest, communicator);
          const unsigned int chooser = Utilities::MPI::min(closest == global && std::isfinite(closest) ?
                                                             rank :
                                                             std::numeric_limits<unsigned int>::max(),
                                                           communicator);
          if (chooser == rank)
            probe.nodes.push_back(best);
        }
    }


    std::vector<BodyMotion>
    NodeSets::body_motions(const NodalState &nodal, const unsigned int n_bodies, const MPI_Comm communicator) const
    {
      // Mass, momentum x, y, z and kinetic energy per body: owned nodes only,
      // so every node counts once.
      std::vector<double> local(5 * n_bodies, 0.);
      for (unsigned int k = 0; k < owned.size(); ++k)
        {
          double *           row = &local[5 * owned_body[k]];
          const unsigned int i   = owned[k];
          const double       m   = nodal.mass.local_element(i);
          row[0] += m;
          for (unsigned int c = 0; c < 3; ++c)
            {
              const double v = nodal.velocity.local_element(i + c);
              row[1 + c] += m * v;
              row[4] += 0.5 * m * v * v;
            }
        }
      std::vector<double> global(local.size());
      Utilities::MPI::sum(local, communicator, global);
      std::vector<BodyMotion> result(n_bodies);
      for (unsigned int b = 0; b < n_bodies; ++b)
        {
          result[b].mass = global[5 * b];
          for (unsigned int c = 0; c < 3; ++c)
            result[b].momentum[c] = global[5 * b + 1 + c];
          result[b].kinetic = global[5 * b + 4];
        }
      return result;
    }


    std::vector<ProbeMotion>
    NodeSets::probe_motions(const NodalState &nodal, const std::vector<Body> &bodies,
                            const MPI_Comm communicator) const
    {
      // Σ m, Σ m u, Σ m v and the node count per probe, over owned nodes.
      std::vector<double> local(8 * probes.size(), 0.);
      for (unsigned int p = 0; p < probes.size(); ++p)
        for (const unsigned int i : probes[p].nodes)
          {
            double *     row = &local[8 * p];
            const double m   = nodal.mass.local_element(i);
            row[0] += m;
            for (unsigned int c = 0; c < 3; ++c)
              {
                row[1 + c] += m * nodal.displacement.local_element(i + c);
                row[4 + c] += m * nodal.velocity.local_element(i + c);
              }
            row[7] += 1;
          }
      std::vector<double> global(local.size());
      Utilities::MPI::sum(local, communicator, global);
      std::vector<ProbeMotion> result(probes.size());
      for (unsigned int p = 0; p < probes.size(); ++p)
        {
          const double *row = &global[8 * p];
          result[p].name    = bodies[probes[p].body].probes[probes[p].probe].name;
          result[p].nodes   = static_cast<unsigned int>(row[7]);
          if (row[0] > 0)
            for (unsigned int c = 0; c < 3; ++c)
              {
                result[p].displacement[c] = row[1 + c] / row[0];
                result[p].velocity[c]     = row[4 + c] / row[0];
              }
        }
      return result;
    }
  } // namespace Solver
} // namespace IceImpact
