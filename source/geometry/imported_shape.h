#pragma once

// What the shapes read from files ('mesh file', 'shell mesh') share: the
// file and its format, scale and shift, and the mesh read at parse time,
// so that its components are known to the rest of the input and a bad file
// is reported before anything runs.

#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/imported_mesh.h>
#include <ice_impact/geometry/shape.h>
#include <ice_impact/utilities/input_error.h>

#include <filesystem>
#include <map>
#include <string>

namespace IceImpact
{
  namespace Geometry
  {
    class ImportedShape : public Shape
    {
    public:
      /** 'Scale' and 'Shift'; @p scaled names what 'Scale' applies to. */
      static void
      declare_scale_and_shift(dealii::ParameterHandler &prm, const std::string &scaled)
      {
        prm.declare_entry("Scale", "1", dealii::Patterns::Double(),
                          "Factor applied to the file's " + scaled + " (e.g. 0.001 for mm).");
        prm.declare_entry("Shift", "0, 0, 0", dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Translation applied after scaling [m].");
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

    protected:
      /**
       * Parse 'File' (which must exist), 'Scale', 'Shift' and 'Format' (a
       * name, or 'from extension' looked up in @p formats: extension ->
       * name); returns the file, sets @p format.
       */
      std::string
      parse_file(dealii::ParameterHandler &prm, const std::map<std::string, std::string> &formats,
                 std::string &format)
      {
        const std::string file = prm.get("File");
        file_entry             = entry_path("File");
        scale                  = get_number(prm, "Scale");
        require(!file.empty(), "File", "no file given");
        require(std::filesystem::is_regular_file(file), "File", "cannot open the file '" + file + "'");
        require(scale > 0, "Scale", "must be positive");
        const auto s = parse_number_list(prm.get("Shift"), "Shift");
        shift        = dealii::Tensor<1, 3>({s[0], s[1], s[2]});
        format       = prm.get("Format");
        if (format == "from extension")
          {
            const auto found = formats.find(std::filesystem::path(file).extension().string());
            std::string known;
            for (const auto &[extension, name] : formats)
              known += (known.empty() ? "" : ", ") + extension;
            require(found != formats.end(), "Format",
                    "the extension of '" + file + "' is none of " + known + ": name the format");
            format = found->second;
          }
        return file;
      }

      ImportedMesh         mesh;
      double               scale = 1;
      std::string          file_entry; ///< full path of 'File', for errors while meshing
      dealii::Tensor<1, 3> shift;
    };
  } // namespace Geometry
} // namespace IceImpact
