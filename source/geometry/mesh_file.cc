#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/geometry/shape.h>
#include <ice_impact/utilities/input_error.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * A hexahedral mesh read from a Gmsh .msh file (formats 2 and 4, via
     * deal.II's GridIn). Physical surface tags become boundary ids, physical
     * volume tags are ignored (the body has one material). Optionally scaled
     * and shifted.
     */
    class MeshFile : public Shape
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("File", "", dealii::Patterns::Anything(),
                          "Gmsh .msh file with hexahedra only (relative to the working "
                          "directory).");
        prm.declare_entry("Scale", "1", dealii::Patterns::Double(),
                          "Factor applied to the coordinates (e.g. 0.001 for mm).");
        prm.declare_entry("Shift", "0, 0, 0",
                          dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                          "Translation applied after scaling [m].");
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        file       = prm.get("File");
        file_entry = entry_path("File");
        scale = get_number(prm, "Scale");
        require(!file.empty(), "File", "no mesh file given");
        require(std::filesystem::is_regular_file(file), "File",
                "cannot open mesh file '" + file + "'");
        require(scale > 0, "Scale", "must be positive");
        const auto s = parse_number_list(prm.get("Shift"), "Shift");
        shift        = dealii::Tensor<1, 3>({s[0], s[1], s[2]});
      }

      void
      create_mesh(dealii::Triangulation<3> &tria) const override
      {
        dealii::GridIn<3> grid_in;
        grid_in.attach_triangulation(tria);
        std::ifstream in(file);
        // GridIn reports a malformed file by its own line and token only;
        // the user needs the mesh file and the entry that names it.
        try
          {
            grid_in.read_msh(in);
          }
        catch (const dealii::ExceptionBase &error)
          {
            std::ostringstream reason;
            error.print_info(reason);
            throw InputError(file_entry, "cannot read Gmsh file '" + file + "': " +
                                           trim_message(reason.str()));
          }
        catch (const std::exception &error)
          {
            throw InputError(file_entry,
                             "cannot read Gmsh file '" + file + "': " + error.what());
          }
        if (tria.n_active_cells() == 0 || !tria.all_reference_cells_are_hyper_cube())
          throw InputError(file_entry, "Gmsh file '" + file +
                                         "' must hold hexahedra, and hexahedra only");
        dealii::GridTools::scale(scale, tria);
        dealii::GridTools::shift(shift, tria);
        for (const auto &cell : tria.active_cell_iterators())
          {
            cell->set_material_id(0);
            cell->set_manifold_id(dealii::numbers::flat_manifold_id);
          }
      }

    private:
      /** deal.II's message without its surrounding blank lines. */
      static std::string
      trim_message(std::string text)
      {
        text.erase(0, text.find_first_not_of(" \t\n"));
        text.erase(text.find_last_not_of(" \t\n") + 1);
        return text;
      }

      std::string          file;
      std::string          file_entry; ///< full path of 'File', for errors while meshing
      double               scale = 1;
      dealii::Tensor<1, 3> shift;
    };
  } // namespace Geometry
} // namespace IceImpact

ICE_IMPACT_REGISTER_SHAPE(IceImpact::Geometry::MeshFile,
                          "mesh file",
                          "hexahedral Gmsh .msh mesh; physical surface tags are boundary ids")
