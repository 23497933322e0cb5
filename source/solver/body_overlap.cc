#include <deal.II/base/bounding_box.h>
#include <deal.II/numerics/rtree.h>

#include <ice_impact/geometry/surface_distance.h>
#include <ice_impact/solver/body_overlap.h>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    Overlap
    deepest_overlap(const std::vector<Body> &bodies)
    {
      Overlap deepest;
      for (unsigned int outer = 0; outer < bodies.size(); ++outer)
        {
          const Triangulation<3> &mesh = *bodies[outer].mesh;
          std::vector<Triangulation<3>::active_cell_iterator> cells;
          std::vector<std::pair<BoundingBox<3>, unsigned int>> boxes;
          for (const auto &cell : mesh.active_cell_iterators())
            {
              boxes.emplace_back(cell->bounding_box(), cells.size());
              cells.push_back(cell);
            }
          const auto tree = pack_rtree(boxes);
          // Depth below the whole boundary, held faces included.
          std::unique_ptr<Geometry::SurfaceDistance> boundary;
          for (unsigned int inner = 0; inner < bodies.size(); ++inner)
            {
              if (inner == outer)
                continue;
              for (const Point<3> &p : bodies[inner].mesh->get_vertices())
                {
                  std::vector<std::pair<BoundingBox<3>, unsigned int>> hits;
                  tree.query(boost::geometry::index::intersects(p), std::back_inserter(hits));
                  bool inside = false;
                  for (const auto &hit : hits)
                    inside = inside || cells[hit.second]->point_inside(p);
                  if (!inside)
                    continue;
                  if (!boundary)
                    boundary = std::make_unique<Geometry::SurfaceDistance>(mesh, std::set<types::boundary_id>());
                  const double depth = (*boundary)(p);
                  if (depth > deepest.depth)
                    deepest = {inner, outer, depth, p};
                }
            }
        }
      return deepest;
    }
  } // namespace Solver
} // namespace IceImpact
