#include <deal.II/base/geometry_info.h>

#include <ice_impact/contact/exterior_surface.h>

namespace IceImpact
{
  namespace Contact
  {
    using namespace dealii;

    FaceNeighbors
    find_face_neighbors(const DoFHandler<3> &dof_handler)
    {
      FaceNeighbors neighbors(dof_handler.get_triangulation().n_active_cells());
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : GeometryInfo<3>::face_indices())
          neighbors[cell->active_cell_index()][f] =
            cell->is_artificial()         ? -2 :
            cell->face(f)->at_boundary()  ? -1 :
            cell->neighbor(f)->is_artificial() ? -2 :
                                            static_cast<int>(cell->neighbor(f)->active_cell_index());
      return neighbors;
    }


    ExteriorSurface
    extract_exterior_surface(const DoFHandler<3> &              dof_handler,
                             const std::vector<char> &          has_element,
                             const FaceNeighbors &              neighbors,
                             const Utilities::MPI::Partitioner &partitioner,
                             const std::vector<unsigned int> &  body_of_part)
    {
      ExteriorSurface                      surface;
      std::vector<bool>                    listed(partitioner.locally_owned_size() / 3, false);
      std::vector<types::global_dof_index> dofs(24);
      // deal.II numbers a face's vertices lexicographically; 0, 1, 3, 2 is
      // the cyclic order.
      constexpr unsigned int cyclic[4] = {0, 1, 3, 2};
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          if (cell->is_artificial() || !has_element[cell->active_cell_index()])
            continue;
          // Exposed faces: at the boundary or next to a cell without element.
          const auto &next    = neighbors[cell->active_cell_index()];
          const auto  exposed = [&](const unsigned int f) { return next[f] == -1 || (next[f] >= 0 && !has_element[next[f]]); };
          bool        any     = false;
          for (const unsigned int f : GeometryInfo<3>::face_indices())
            any = any || exposed(f);
          if (!any)
            continue;
          cell->get_dof_indices(dofs);
          for (const unsigned int f : GeometryInfo<3>::face_indices())
            {
              if (!exposed(f))
                continue;
              std::array<types::global_dof_index, 4> nodes;
              bool                                   has_owned_node = false;
              for (unsigned int k = 0; k < 4; ++k)
                {
                  nodes[k] = dofs[3 * GeometryInfo<3>::face_to_cell_vertices(f, cyclic[k])];
                  has_owned_node = has_owned_node || partitioner.in_local_range(nodes[k]);
                }
              // A ghost cell's neighbour across a face with an owned node
              // contains that node, so it is owned or ghost, never
              // artificial: whether it carries an element is known.
              if (!cell->is_locally_owned() && !has_owned_node)
                continue;

              for (const auto node : nodes)
                if (partitioner.in_local_range(node))
                  {
                    const unsigned int local = partitioner.global_to_local(node);
                    if (!listed[local / 3])
                      {
                        listed[local / 3] = true;
                        surface.owned_nodes.push_back(local);
                        surface.owned_node_bodies.push_back(body_of_part[cell->material_id()]);
                      }
                  }
              if (!cell->is_locally_owned())
                continue;

              // Orient outwards: the normal must point from the cell centre
              // to the face centre.
              const Point<3> v0 = cell->vertex(GeometryInfo<3>::face_to_cell_vertices(f, 0));
              const Point<3> v1 = cell->vertex(GeometryInfo<3>::face_to_cell_vertices(f, 1));
              const Point<3> v2 = cell->vertex(GeometryInfo<3>::face_to_cell_vertices(f, 3));
              const Point<3> v3 = cell->vertex(GeometryInfo<3>::face_to_cell_vertices(f, 2));
              const Tensor<1, 3> normal = cross_product_3d(v2 - v0, v3 - v1);
              if (normal * (cell->face(f)->center() - cell->center()) < 0)
                std::swap(nodes[1], nodes[3]);
              SurfaceFace face;
              face.nodes = nodes;
              for (unsigned int I = 0; I < 8; ++I)
                face.cell_nodes[I] = dofs[3 * I];
              face.body = body_of_part[cell->material_id()];
              surface.owned_faces.push_back(face);
            }
        }
      return surface;
    }
  } // namespace Contact
} // namespace IceImpact
