#include <deal.II/grid/grid_generator.h>

#include <ice_impact/geometry/shape.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * The cubic iceberg of paper §3.3 (Fig. 10), striking face-first: a
     * cube of edge a (default 3 m, the prism's size of paper §3.2; the paper
     * gives none for the cube) whose back face (boundary id 1, held and
     * driven) lies on the plane z = z_c, centred at the centre, and whose
     * striking face is z = z_c - a. Near-cubic elements of about the element
     * size. Boundary ids: 0 the five exposed faces, 1 the back face.
     */
    class Cube : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Edge length", "3", dealii::Patterns::Double(), "Edge length a [m].");
        prm.declare_entry("Element size", "0.05", dealii::Patterns::Double(),
                          "Target edge length of the hexahedra [m]; each edge gets "
                          "round(a / element size) elements.");
        prm.declare_entry("Center", "0, 0, 0",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Centre of the back face [m]; the striking face is at "
                          "center - (0, 0, a).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        edge = prm.get_double("Edge length");
        h    = prm.get_double("Element size");
        require(edge > 0, "Edge length", "must be positive");
        require(h > 0 && h <= edge, "Element size", "must be positive and not exceed the edge length");
        const auto c = parse_number_list(prm.get("Center"), "Center");
        center       = dealii::Point<3>(c[0], c[1], c[2]);
      }

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        const unsigned int n = std::max(1, static_cast<int>(std::lround(edge / h)));
        const dealii::Point<3> low  = center + dealii::Point<3>(-edge / 2, -edge / 2, -edge);
        const dealii::Point<3> high = center + dealii::Point<3>(edge / 2, edge / 2, 0);
        dealii::GridGenerator::subdivided_hyper_rectangle(tria, {n, n, n}, low, high,
                                                          /*colorize=*/true);
        // colorize numbers the faces 0-5 (z+ = 5, the back face) and the
        // cells by octant; the cube is one component.
        for (const auto &cell : tria.active_cell_iterators())
          {
            cell->set_material_id(0);
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                cell->face(f)->set_boundary_id(cell->face(f)->boundary_id() == 5 ? 1 : 0);
          }
      }

      std::set<dealii::types::boundary_id>
      default_held_boundary_ids() const override
      {
        return {1};
      }

    private:
      double           edge = 3;
      double           h    = 0.05;
      dealii::Point<3> center;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::Cube,
                          "cube",
                          "cube striking face-first (towards -z), back face at the centre; "
                          "boundary ids 0 = exposed faces, 1 = back face")
