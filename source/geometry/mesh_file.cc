#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/imported_mesh.h>
#include <ice_impact/geometry/shape.h>
#include <ice_impact/utilities/input_error.h>

#include <filesystem>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * A hexahedral mesh read from a file: Gmsh (.msh), Abaqus (.inp) or VTK
     * (.vtu, legacy .vtk). The file's parts (physical volumes, element sets, cell-data
     * values) are the body's components with their names; its tagged
     * surfaces are boundary ids (doc/running.md, "Meshes from files").
     * Optionally scaled and shifted. The file is read when the parameters are
     * parsed, so that its components are known to the rest of the input and
     * a bad file is reported before anything runs.
     */
    class MeshFile : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("File", "", dealii::Patterns::Anything(),
                          "Mesh file of 8-node hexahedra (relative to the working directory): "
                          "Gmsh ASCII 2.2 or 4.1 (.msh; physical volumes are the components, "
                          "named from $PhysicalNames; physical surface tags are boundary ids), "
                          "Abaqus input (.inp; the element sets of *SOLID SECTION, else of "
                          "*ELEMENT, are the components; *SURFACE sets are boundary ids 1, 2, "
                          "... in the order of the file), or VTK unstructured grid (XML .vtu "
                          "or legacy ASCII .vtk; see 'Component data array').");
        prm.declare_entry("Format", "from extension",
                          dealii::Patterns::Selection("from extension|gmsh|abaqus|vtu|vtk"),
                          "Format of 'File': 'from extension' (.msh gmsh, .inp abaqus, .vtu "
                          "vtu, .vtk vtk) or named.");
        prm.declare_entry("Component data array", "MaterialID", dealii::Patterns::Anything(),
                          "For .vtu and .vtk files: the integer cell-data array whose values are the "
                          "components of the hexahedra (in ascending order) and the boundary "
                          "ids of the quadrilaterals; without it the mesh is one component.");
        prm.declare_entry("Scale", "1", dealii::Patterns::Double(),
                          "Factor applied to the coordinates (e.g. 0.001 for mm).");
        prm.declare_entry("Shift", "0, 0, 0",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Translation applied after scaling [m].");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        const std::string file = prm.get("File");
        file_entry             = entry_path("File");
        scale                  = get_number(prm, "Scale");
        require(!file.empty(), "File", "no mesh file given");
        require(std::filesystem::is_regular_file(file), "File", "cannot open mesh file '" + file + "'");
        require(scale > 0, "Scale", "must be positive");
        const auto s = parse_number_list(prm.get("Shift"), "Shift");
        shift        = dealii::Tensor<1, 3>({s[0], s[1], s[2]});

        std::string format = prm.get("Format");
        if (format == "from extension")
          {
            const std::string extension = std::filesystem::path(file).extension().string();
            format = extension == ".msh" ? "gmsh" : extension == ".inp" ? "abaqus" : extension == ".vtu" ? "vtu" :
                     extension == ".vtk" ? "vtk" : "";
            require(!format.empty(), "Format",
                    "the extension of '" + file + "' is none of .msh, .inp, .vtu, .vtk: name the format");
          }
        try
          {
            mesh = format == "gmsh"   ? read_gmsh(file) :
                   format == "abaqus" ? read_abaqus(file) :
                   format == "vtu"    ? read_vtu(file, prm.get("Component data array")) :
                                        read_vtk_legacy(file, prm.get("Component data array"));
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
        dealii::GridTools::scale(scale, tria);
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
        return mesh.summary();
      }

    private:
      ImportedMesh         mesh;
      std::string          file_entry; ///< full path of 'File', for errors while meshing
      double               scale = 1;
      dealii::Tensor<1, 3> shift;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::MeshFile,
                          "mesh file",
                          "hexahedral mesh from a Gmsh, Abaqus or VTK file; its parts are the "
                          "components, its tagged surfaces boundary ids")
