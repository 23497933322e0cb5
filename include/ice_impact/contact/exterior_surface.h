#pragma once

#include <deal.II/base/partitioner.h>
#include <deal.II/dofs/dof_handler.h>

#include <boost/serialization/array.hpp>

#include <array>
#include <vector>

namespace IceImpact
{
  namespace Contact
  {
    /**
     * A face of the exterior surface: a face of an active cell with no
     * active cell on its other side (the boundary of the mesh, or a
     * neighbour that has eroded), as LS-DYNA's eroding contacts rebuild it.
     */
    struct SurfaceFace
    {
      /**
       * Global DoF index of component 0 of the face's vertices, in cyclic
       * order such that (x2 - x0) × (x3 - x1) points out of the cell.
       */
      std::array<dealii::types::global_dof_index, 4> nodes;
      /** The same for the 8 vertices of its cell: a node never contacts its own cells. */
      std::array<dealii::types::global_dof_index, 8> cell_nodes;
      /** Body of its cell (index into the solver's bodies). */
      unsigned int body;

      /** For Utilities::MPI::some_to_some (which copies the bytes of this trivially copyable type). */
      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int /*version*/)
      {
        archive &nodes &cell_nodes &body;
      }
    };

    /** The exterior surface as one rank sees it. */
    struct ExteriorSurface
    {
      /** Exterior faces of the locally owned active cells (each face on one rank only). */
      std::vector<SurfaceFace> owned_faces;
      /**
       * Owned nodes (local vector index of component 0) that lie on an
       * exterior face of an owned or ghost cell: every node of the surface
       * is on exactly one rank's list.
       */
      std::vector<unsigned int> owned_nodes;
      /** Body of each node in owned_nodes. */
      std::vector<unsigned int> owned_node_bodies;
    };

    /**
     * For each active cell this rank sees (by active cell index), the active
     * cell index of its neighbour across each face, -1 at the boundary of
     * the mesh, -2 where the neighbour is artificial or the cell itself is.
     * It changes only when the ranks' cells do; looking neighbours up in it
     * is much cheaper than through the triangulation.
     */
    using FaceNeighbors = std::vector<std::array<int, 6>>;
    FaceNeighbors
    find_face_neighbors(const dealii::DoFHandler<3> &dof_handler);

    /**
     * Extract the exterior surface of the cells that carry an element,
     * @p has_element[active cell index] != 0 for owned and ghost cells (the
     * others have eroded), in the numbering of @p partitioner (the solver's
     * vectors). Faces are oriented with the reference positions of their
     * vertices. A cell's material id indexes @p body_of_part, which gives
     * its body.
     */
    ExteriorSurface
    extract_exterior_surface(const dealii::DoFHandler<3> &              dof_handler,
                             const std::vector<char> &                  has_element,
                             const FaceNeighbors &                      neighbors,
                             const dealii::Utilities::MPI::Partitioner &partitioner,
                             const std::vector<unsigned int> &          body_of_part);
  } // namespace Contact
} // namespace IceImpact
