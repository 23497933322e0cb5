#pragma once

#include <ice_impact/solver/body.h>
#include <ice_impact/solver/distributed_mesh.h>
#include <ice_impact/solver/nodal_loads.h>
#include <ice_impact/solver/nodal_state.h>
#include <ice_impact/solver/solver_reports.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The nodes this rank owns, by local vector index of their first
     * component: each once with its body, and every body's probes
     * ('Output/Probes') as lists of them. Rebuilt whenever the elements
     * change (setup, erosion, resume), since a node whose cells have all
     * failed is no longer listed.
     */
    class NodeSets
    {
    public:
      /** The owned nodes of a probe: body @p body's probe @p probe. */
      struct ProbeNodes
      {
        unsigned int              body, probe;
        std::vector<unsigned int> nodes;
      };

      /**
       * List the owned nodes of the cells with elements, in the order of
       * the cells, and the probes' nodes; each node's prescribed motion goes
       * to @p loads (collective: a nearest-node probe takes the node
       * closest to its point on all ranks, the lowest rank on a tie).
       */
      void
      build(const DistributedMesh &mesh, const std::vector<Body> &bodies, const std::vector<Part> &parts,
            const NodalState &nodal, NodalLoads &loads);

      /** Mass, momentum and kinetic energy of each of @p n_bodies bodies (collective). */
      std::vector<BodyMotion>
      body_motions(const NodalState &nodal, const unsigned int n_bodies, const MPI_Comm communicator) const;

      /** Mean motion of every probe, in the order of the bodies and their probes (collective). */
      std::vector<ProbeMotion>
      probe_motions(const NodalState &nodal, const std::vector<Body> &bodies, const MPI_Comm communicator) const;

      std::vector<unsigned int> owned;      ///< owned node indices (local, component 0) of the active cells
      std::vector<unsigned int> owned_body; ///< body of each of owned
      std::vector<ProbeNodes>   probes;     ///< every body's probes in order

    private:
      /** Part of build(): a nearest-node probe's node, on the rank that has it. */
      void
      find_nearest_nodes(const std::vector<Body> &bodies, const VectorType &reference_position,
                         const MPI_Comm communicator);
    };
  } // namespace Solver
} // namespace IceImpact
