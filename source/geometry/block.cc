#include <deal.II/grid/grid_generator.h>

#include <ice_impact/geometry/shape.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * A rectangular block [origin, origin + size], meshed with near-cubic
     * hexahedra of about the element size. Boundary ids: 0/1 the faces
     * x = min/max, 2/3 y = min/max, 4/5 z = min/max.
     */
    class Block : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Size", "1.6, 1.6, 1.6",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Edge lengths along x, y, z [m].");
        prm.declare_entry("Origin", "0, 0, 0",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Corner with the smallest coordinates [m].");
        prm.declare_entry("Element size", "0.05", dealii::Patterns::Double(),
                          "Target edge length of the hexahedra [m]; each edge gets "
                          "round(length / element size) elements (at least 1).");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        const auto s = parse_number_list(prm.get("Size"), "Size");
        const auto o = parse_number_list(prm.get("Origin"), "Origin");
        h            = get_number(prm, "Element size");
        require(h > 0, "Element size", "must be positive");
        for (unsigned int d = 0; d < 3; ++d)
          {
            require(s[d] > 0, "Size", "edge lengths must be positive");
            size[d]   = s[d];
            origin[d] = o[d];
          }
      }

      ElementEstimate
      estimate_elements() const override
      {
        double n = 1;
        for (unsigned int d = 0; d < 3; ++d)
          n *= edge_elements(d);
        return {n, "Element size"};
      }

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        std::vector<unsigned int> repetitions(3);
        for (unsigned int d = 0; d < 3; ++d)
          repetitions[d] = static_cast<unsigned int>(edge_elements(d));
        dealii::GridGenerator::subdivided_hyper_rectangle(tria, repetitions, origin,
                                                          origin + size, /*colorize=*/true);
        // colorize also numbers the cells by octant; the block is one component.
        for (const auto &cell : tria.active_cell_iterators())
          cell->set_material_id(0);
      }

    private:
      /** Elements along edge @p d (a double: the estimate may be huge). */
      double
      edge_elements(const unsigned int d) const
      {
        return std::max(1., std::round(size[d] / h));
      }

      dealii::Point<3> size{1.6, 1.6, 1.6};
      dealii::Point<3> origin;
      double           h = 0.05;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::Block,
                          "block",
                          "rectangular block; boundary ids 0-5 = x-, x+, y-, y+, z-, z+ faces")
