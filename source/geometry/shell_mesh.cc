#include <deal.II/base/utilities.h>

#include <ice_impact/geometry/shell_model.h>

#include <algorithm>
#include <cmath>

#include "imported_shape.h"

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * A shell finite element model (Gmsh quadrilaterals with physical
     * surfaces, or Abaqus 4-node shells with *SHELL SECTION) extruded into
     * one solid-shell hexahedron through the thickness of each shell, for
     * 'Element technology = solid shell' (doc/running.md, "Shell models").
     * The parts are the body's components.
     */
    class ShellMesh : public ImportedShape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("File", "", dealii::Patterns::Anything(),
                          "Shell model of 4-node quadrilaterals (relative to the working "
                          "directory): Gmsh ASCII 2.2 or 4.1 (.msh; physical surfaces are the "
                          "parts, physical curves tag edges with their tag) or Abaqus input "
                          "(.inp; S4, S4R, ... shells; the element sets of *SHELL SECTION are "
                          "the parts, with their thickness and OFFSET; *NSET node sets tag "
                          "the free edges they hold as boundary ids 3, 4, ...).");
        prm.declare_entry("Format", "from extension", dealii::Patterns::Selection("from extension|gmsh|abaqus"),
                          "Format of 'File': 'from extension' (.msh gmsh, .inp abaqus) or named.");
        prm.declare_entry("Thicknesses", "", dealii::Patterns::Anything(),
                          "Plate thickness of parts, 'part: t, part: t' [m, after 'Scale'], by "
                          "the parts' names in the file; needed for every part the file gives "
                          "no thickness (a Gmsh file gives none), and replaces the file's.");
        prm.declare_entry("Upper face boundary id", "1", dealii::Patterns::Integer(0, 254),
                          "Boundary id of the faces on the side of the shells' normals (the "
                          "side their corners run counter-clockwise about).");
        prm.declare_entry("Lower face boundary id", "2", dealii::Patterns::Integer(0, 254),
                          "Boundary id of the faces on the other side.");
        declare_scale_and_shift(prm, "coordinates and thicknesses");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        // The thicknesses are checked before the file is read.
        std::vector<std::pair<std::string, double>> thicknesses;
        for (const std::string &pair : dealii::Utilities::split_string_list(prm.get("Thicknesses")))
          {
            const auto colon = pair.rfind(':');
            require(colon != std::string::npos, "Thicknesses", "'" + pair + "' is not 'part: thickness'");
            const double t = parse_number_list(pair.substr(colon + 1), "Thicknesses").at(0);
            require(t > 0, "Thicknesses", "the thickness in '" + pair + "' must be positive");
            thicknesses.push_back({dealii::Utilities::trim(pair.substr(0, colon)), t});
          }
        std::string       format;
        const std::string file = parse_file(prm, {{".msh", "gmsh"}, {".inp", "abaqus"}}, format);
        const auto upper = static_cast<dealii::types::boundary_id>(prm.get_integer("Upper face boundary id"));
        const auto lower = static_cast<dealii::types::boundary_id>(prm.get_integer("Lower face boundary id"));
        require(upper != lower, "Lower face boundary id", "must differ from 'Upper face boundary id'");

        try
          {
            model = format == "gmsh" ? read_gmsh_shells(file) : read_abaqus_shells(file);
          }
        catch (const MeshFileError &error)
          {
            input_error("File", error.what());
          }
        for (auto &x : model.vertices)
          x *= scale;
        for (double &t : model.part_thickness)
          t *= scale;

        // 'part: t' pairs, by the parts' names in the file.
        for (const auto &[name, t] : thicknesses)
          {
            const auto  part = std::find(model.part_names.begin(), model.part_names.end(), name);
            std::string known;
            for (const auto &n : model.part_names)
              known += (known.empty() ? "" : ", ") + n;
            require(part != model.part_names.end(), "Thicknesses",
                    "'" + file + "' has no part '" + name + "'; its parts: " + known);
            model.part_thickness[part - model.part_names.begin()] = t;
          }
        for (std::size_t p = 0; p < model.part_names.size(); ++p)
          require(model.part_thickness[p] > 0, "Thicknesses",
                  "the part '" + model.part_names[p] + "' of '" + file +
                    "' has no thickness: give it as '" + model.part_names[p] + ": t'");
        for (const auto &edge : model.edges)
          require(edge.id != upper && edge.id != lower, "File",
                  "'" + file + "' tags edges with the boundary id " + std::to_string(edge.id) +
                    ", which the upper or lower faces have: choose other face ids");
        try
          {
            mesh = model.extrude(upper, lower);
          }
        catch (const MeshFileError &error)
          {
            input_error("File", error.what());
          }
      }

      std::string
      summary() const override
      {
        std::string ids;
        for (const auto &name : mesh.boundary_names)
          ids += (ids.empty() ? "" : ", ") + name;
        return model.summary() + "; boundary ids " + ids;
      }

    private:
      ShellModel model;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::ShellMesh,
                          "shell mesh",
                          "a shell model (Gmsh or Abaqus quadrilaterals, thickness per part) "
                          "extruded to one solid-shell hexahedron through the thickness")
