#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/shape.h>
#include <ice_impact/geometry/shell_model.h>
#include <ice_impact/utilities/input_error.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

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
    class ShellMesh : public Shape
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
        prm.declare_entry("Scale", "1", dealii::Patterns::Double(),
                          "Factor applied to the file's coordinates and thicknesses (e.g. 0.001 "
                          "for mm).");
        prm.declare_entry("Shift", "0, 0, 0", dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Translation applied after scaling [m].");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        const std::string file = prm.get("File");
        file_entry             = entry_path("File");
        const double scale     = get_number(prm, "Scale");
        require(!file.empty(), "File", "no shell model file given");
        require(std::filesystem::is_regular_file(file), "File", "cannot open shell model file '" + file + "'");
        require(scale > 0, "Scale", "must be positive");
        const auto s = parse_number_list(prm.get("Shift"), "Shift");
        shift        = dealii::Tensor<1, 3>({s[0], s[1], s[2]});
        const auto upper = static_cast<dealii::types::boundary_id>(prm.get_integer("Upper face boundary id"));
        const auto lower = static_cast<dealii::types::boundary_id>(prm.get_integer("Lower face boundary id"));
        require(upper != lower, "Lower face boundary id", "must differ from 'Upper face boundary id'");

        std::string format = prm.get("Format");
        if (format == "from extension")
          {
            const std::string extension = std::filesystem::path(file).extension().string();
            format = extension == ".msh" ? "gmsh" : extension == ".inp" ? "abaqus" : "";
            require(!format.empty(), "Format", "the extension of '" + file + "' is neither .msh nor .inp: name the format");
          }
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

        // 'part: t' pairs by the parts' names.
        for (const std::string &pair : dealii::Utilities::split_string_list(prm.get("Thicknesses")))
          {
            const auto colon = pair.rfind(':');
            require(colon != std::string::npos, "Thicknesses", "'" + pair + "' is not 'part: thickness'");
            const std::string name = dealii::Utilities::trim(pair.substr(0, colon));
            const auto        part = std::find(model.part_names.begin(), model.part_names.end(), name);
            std::string       known;
            for (const auto &n : model.part_names)
              known += (known.empty() ? "" : ", ") + n;
            require(part != model.part_names.end(), "Thicknesses",
                    "'" + file + "' has no part '" + name + "'; its parts: " + known);
            const double t = parse_number_list(pair.substr(colon + 1), "Thicknesses").at(0);
            require(t > 0, "Thicknesses", "the thickness of '" + name + "' must be positive");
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

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        try
          {
            mesh.create_triangulation(tria);
          }
        catch (const MeshFileError &error)
          {
            throw InputError(file_entry, error.what());
          }
        dealii::GridTools::shift(shift, tria);
      }

      ElementEstimate
      estimate_elements() const override
      {
        return {static_cast<double>(mesh.cells.size()), "File"};
      }

      std::vector<std::string>
      default_component_names() const override
      {
        return mesh.part_names;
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
      ShellModel           model;
      ImportedMesh         mesh;
      std::string          file_entry;
      dealii::Tensor<1, 3> shift;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::ShellMesh,
                          "shell mesh",
                          "a shell model (Gmsh or Abaqus quadrilaterals, thickness per part) "
                          "extruded to one solid-shell hexahedron through the thickness")
