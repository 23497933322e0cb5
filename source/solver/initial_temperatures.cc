#include <ice_impact/geometry/surface_distance.h>
#include <ice_impact/solver/initial_temperatures.h>

#include <memory>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    void
    set_initial_temperatures(const std::vector<Body> &bodies, const std::vector<Part> &parts,
                             const std::vector<typename DoFHandler<3>::active_cell_iterator> &element_cells,
                             ElementArrays &                                                  elements)
    {
      std::vector<std::unique_ptr<Geometry::SurfaceDistance>> distances;
      for (const Body &b : bodies)
        distances.push_back(std::make_unique<Geometry::SurfaceDistance>(*b.mesh, b.held_boundary_ids));
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          const unsigned int    b      = parts[element_cells[e]->material_id()].body;
          Material::PointState &state  = elements.states[e];
          const Point<3>        center = element_cells[e]->center();
          state.depth = distances[b]->n_exposed_faces() > 0 ? (*distances[b])(center) : 0.;
          state.temperature = bodies[b].temperature_profile ?
                                bodies[b].temperature_profile->temperature(state.depth) :
                                0.;
          bodies[b].material->initialize_point(state, elements.history_row(e));
          for (unsigned int k = 0; k < elements.n_points[e]; ++k)
            {
              const unsigned int point     = elements.first_point[e] + k;
              elements.points[point].depth       = state.depth;
              elements.points[point].temperature = state.temperature;
              bodies[b].material->initialize_point(elements.points[point],
                                                   elements.point_history_row(point));
            }
        }
    }
  } // namespace Solver
} // namespace IceImpact
