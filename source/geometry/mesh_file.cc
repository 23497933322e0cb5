#include "imported_shape.h"

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * A hexahedral mesh read from a file: Gmsh (.msh), Abaqus (.inp) or VTK
     * (.vtu, legacy .vtk). The file's parts (physical volumes, element sets, cell-data
     * values) are the body's components with their names; its tagged
     * surfaces are boundary ids (doc/running.md, "Meshes from files").
     * Optionally scaled and shifted.
     */
    class MeshFile : public ImportedShape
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
        declare_scale_and_shift(prm, "coordinates");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        std::string       format;
        const std::string file =
          parse_file(prm, {{".msh", "gmsh"}, {".inp", "abaqus"}, {".vtu", "vtu"}, {".vtk", "vtk"}}, format);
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
        for (auto &x : mesh.vertices)
          x *= scale;
      }

      std::string
      summary() const override
      {
        return mesh.summary();
      }

    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::MeshFile,
                          "mesh file",
                          "hexahedral mesh from a Gmsh, Abaqus or VTK file; its parts are the "
                          "components, its tagged surfaces boundary ids")
