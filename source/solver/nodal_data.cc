// What ExplicitSolver's nodes take from its elements: the lumped mass, the
// node sets (owned, prescribed, probes), the loads' faces, the exterior
// surface and the thickness fibres of selective mass scaling.

#include <ice_impact/solver/explicit_solver.h>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    namespace
    {
      /**
       * The thickness fibres of the solid-shell cells this rank sees: the
       * node pairs of each deformable cell whose technology has thickness
       * modes, with their pair masses, into @p owned_pairs or @p ghost_pairs.
       */
      void
      find_thickness_fibres(const DistributedMesh &mesh, const std::vector<Body> &bodies,
                            const std::vector<Part> &parts, std::vector<SelectiveMassScaling::Pair> &owned_pairs,
                            std::vector<SelectiveMassScaling::Pair> &ghost_pairs)
      {
        // Fibres of the owned solid-shell cells, and of the ghost ones, which
        // tell where other ranks' fibres reach (selective_mass_scaling.h).
        std::vector<types::global_dof_index> dofs(mesh.fe[mesh.active_fe].n_dofs_per_cell());
        for (const auto &cell : mesh.dof_handler.active_cell_iterators())
          if (!cell->is_artificial() && mesh.has_element[cell->active_cell_index()] &&
              bodies[parts[cell->material_id()].body].technology->has_thickness_modes() &&
              !bodies[parts[cell->material_id()].body].is_rigid())
            {
              const Body &body = bodies[parts[cell->material_id()].body];
              double X[8][3], Xl[8][3];
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int c = 0; c < 3; ++c)
                  X[I][c] = cell->vertex(I)[c];
              const auto order = body.technology->vertex_order(X);
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int c = 0; c < 3; ++c)
                  Xl[I][c] = X[order[I]][c];
              const std::array<double, 3> beta =
                body.technology->pair_mass(Xl, body.material->density());
              cell->get_dof_indices(dofs);
              const auto node = [&](const unsigned int I) { return dofs[3 * order[I]]; };
              auto &     pairs = cell->is_locally_owned() ? owned_pairs : ghost_pairs;
              // The four pairs across local direction d: I and I + 2^d.
              for (unsigned int d = 0; d < 3; ++d)
                if (beta[d] > 0)
                  for (unsigned int I = 0; I < 8; ++I)
                    if (!(I & (1u << d)))
                      pairs.push_back({node(I), node(I | (1u << d)), beta[d]});
            }
      }
    } // namespace


    void
    ExplicitSolver::build_nodal_data()
    {
      nodal.lump_mass(elements);
      node_sets.build(mesh, bodies, parts, nodal, loads);
      loads.set_mass_damping(bodies, node_sets.owned, node_sets.owned_body, nodal.displacement.locally_owned_size());
      loads.find_pressure_faces(mesh, bodies, parts, *nodal.displacement.get_partitioner());

      std::vector<unsigned int> body_of_part;
      for (const Part &part : parts)
        body_of_part.push_back(part.body);
      surface = Contact::extract_exterior_surface(mesh.dof_handler, mesh.has_element, mesh.face_neighbors,
                                                  *nodal.displacement.get_partitioner(), body_of_part);

      std::vector<SelectiveMassScaling::Pair> owned_pairs, ghost_pairs;
      find_thickness_fibres(mesh, bodies, parts, owned_pairs, ghost_pairs);
      mass_scaling.reinit(owned_pairs, ghost_pairs, loads.prescribed(), nodal.mass);
    }
  } // namespace Solver
} // namespace IceImpact
