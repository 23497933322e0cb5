#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <ice_impact/geometry/shape.h>
#include <ice_impact/solver/body.h>

#include <memory>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Collision
  {
    /**
     * One body of a collision scenario as the parameter file describes it,
     * subsection "Bodies/<name>" (doc/running.md, "Bodies"): shape, placement,
     * material model with its own parameters, temperature profile, held
     * faces, components and boundary conditions.
     */
    class BodyDescription
    {
    public:
      /** Declare the entries of one body (inside its subsection). */
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /** Read body @p name (inside its subsection). */
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::string &name);

      /**
       * Mesh the shape, place it and name its components; its element
       * technology as parsed in @p element.
       */
      Solver::Body
      make_body(const Solver::ElementSettings &element) const;

      const std::string &
      name() const
      {
        return body_name;
      }
      /** "sphere, tsai-wu ice" */
      std::string
      summary() const;
      bool
      is_rigid() const
      {
        return material->is_rigid();
      }
      const Material::Interface &
      material_model() const
      {
        return *material;
      }

      /**
       * The shape's element count, estimated before meshing, with the full
       * path of the entry that sets it ("Bodies/iceberg/Shapes/sphere/
       * Element size").
       */
      const Geometry::Shape::ElementEstimate &
      element_estimate() const
      {
        return estimate;
      }

    private:
      std::string                                    body_name;
      std::string                                    shape_name, material_name;
      std::shared_ptr<const Geometry::Shape>         shape;
      Geometry::Shape::ElementEstimate               estimate;
      std::shared_ptr<const Material::Interface>     material;
      std::shared_ptr<const TemperatureProfile::Interface> profile;
      std::string                                    held_ids_text;
      std::vector<std::string>                       component_names;
      dealii::Tensor<1, 3>                           translation, rotation_axis;
      double                                         rotation_angle = 0; ///< radians
      Solver::BoundaryConditions                     boundary_conditions;
      /** 'Element technology': a name of the ElementTechnologyRegistry. */
      std::string technology_name = "hexahedron";
    };

    /** Names in 'Bodies/Names' of a parameter file or text (read leniently). */
    std::vector<std::string>
    body_names(const std::string &input, const bool is_file);

    /** Declare subsection "Bodies": 'Names' and one subsection per name. */
    void
    declare_bodies(dealii::ParameterHandler &prm, const std::vector<std::string> &names);
  } // namespace Collision
} // namespace IceImpact
