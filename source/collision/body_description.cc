#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/collision/body_description.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <set>

namespace IceImpact
{
  namespace Collision
  {
    using namespace dealii;

    void
    BodyDescription::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Shape", "sphere", Patterns::Selection(Geometry::ShapeRegistry::selection_pattern()),
                        "Geometry and mesh of the body, configured in 'Shapes/<name>'. "
                        "Choices:" +
                          Geometry::ShapeRegistry::documentation());
      prm.declare_entry("Material model", "tsai-wu ice",
                        Patterns::Selection(Material::Registry::selection_pattern()),
                        "Material of the body, with its parameters in 'Material models/<name>' "
                        "of this body (two bodies may use one model with different "
                        "parameters). 'rigid': the body moves with its 'Boundary "
                        "conditions/Driven velocity' as a whole.");
      prm.declare_entry("Element technology", "hexahedron",
                        Patterns::Selection(Solver::ElementTechnologyRegistry::selection_pattern()),
                        "How the body's hexahedral cells become elements; the technologies' "
                        "entries are in the 'Element' section. Choices:" +
                          Solver::ElementTechnologyRegistry::documentation());
      prm.declare_entry("Held boundary ids", "shape default", Patterns::Anything(),
                        "Boundary ids of faces held by a support or driving layer, which "
                        "do not count as exposed surface for the depth and temperature "
                        "(doc/temperature_profiles.md): comma-separated ids, 'none', or "
                        "'shape default' (sphere: its flat back face, id 1; block and mesh "
                        "file: none).");
      prm.declare_entry("Components", "shape default", Patterns::Anything(),
                        "Names of the body's components (parts, for the energy report), "
                        "comma-separated; the k-th name is the component of the cells with "
                        "material id k in the shape's mesh. 'shape default': the shape's "
                        "own names (fpso side segment: outer plating, inner plating, "
                        "transverse web frame, longitudinal girder, platform; the other "
                        "shapes: one component 'all').");
      {
        const ScopedSubsection scope(prm, "Placement");
        prm.declare_entry("Translation", "0, 0, 0", Patterns::List(Patterns::Double(), 3, 3),
                          "Shift of the shape's mesh [m], applied after the rotation.");
        prm.declare_entry("Rotation axis", "0, 0, 1", Patterns::List(Patterns::Double(), 3, 3),
                          "Axis through the origin about which the mesh is rotated.");
        prm.declare_entry("Rotation angle", "0", Patterns::Double(),
                          "Rotation about 'Rotation axis' [degrees], right-handed.");
      }
      {
        const ScopedSubsection shapes(prm, "Shapes");
        Geometry::ShapeRegistry::declare_plugin_parameters(prm);
      }
      Material::declare_parameters(prm);
      TemperatureProfile::declare_parameters(prm);
      Solver::BoundaryConditions::declare_parameters(prm);
    }


    void
    BodyDescription::parse_parameters(ParameterHandler &prm, const std::string &name)
    {
      body_name     = name;
      shape_name    = prm.get("Shape");
      material_name = prm.get("Material model");
      held_ids_text = prm.get("Held boundary ids");
      technology_name = prm.get("Element technology");
      if (held_ids_text != "shape default" && held_ids_text != "none")
        for (const double id : parse_number_list(held_ids_text, "Held boundary ids"))
          require(id >= 0 && id < 255 && id == std::floor(id), "Held boundary ids",
                  "must be 'shape default', 'none' or boundary ids 0-254");
      if (prm.get("Components") != "shape default")
        {
          component_names = Utilities::split_string_list(prm.get("Components"));
          require(!component_names.empty(), "Components", "name at least one component");
          require(std::set<std::string>(component_names.begin(), component_names.end()).size() ==
                    component_names.size(),
                  "Components", "names a component twice");
        }
      {
        const ScopedSubsection scope(prm, "Placement");
        const auto t = parse_number_list(prm.get("Translation"), "Translation");
        const auto a = parse_number_list(prm.get("Rotation axis"), "Rotation axis");
        translation    = Tensor<1, 3>({t[0], t[1], t[2]});
        rotation_axis  = Tensor<1, 3>({a[0], a[1], a[2]});
        rotation_angle = get_number(prm, "Rotation angle") * M_PI / 180.;
        require(rotation_axis.norm() > 0 || rotation_angle == 0, "Rotation axis",
                "must not be zero when the rotation angle is not");
      }
      {
        const ScopedSubsection shapes(prm, "Shapes");
        shape    = Geometry::ShapeRegistry::create(shape_name, prm);
        estimate = shape->estimate_elements();
        if (!estimate.entry.empty())
          estimate.entry = entry_path(shape_name + "/" + estimate.entry);
      }
      if (component_names.empty())
        component_names = shape->default_component_names();
      material = Material::create(material_name, prm);
      profile  = TemperatureProfile::create(prm, material->maximum_temperature());
      boundary_conditions.parse_parameters(prm);
    }


    Solver::Body
    BodyDescription::make_body(const Solver::ElementSettings &element) const
    {
      auto mesh = std::make_shared<Triangulation<3>>();
      shape->create_mesh(*mesh);
      const std::string prefix = "Bodies/" + body_name + "/";
      if (mesh->n_active_cells() == 0)
        throw InputError(prefix + "Shape", "the shape produced no elements");
      for (const auto &cell : mesh->active_cell_iterators())
        if (cell->material_id() >= component_names.size())
          throw InputError(prefix + "Components",
                           "the mesh has cells of material id " +
                             std::to_string(cell->material_id()) + " but only " +
                             std::to_string(component_names.size()) + " component(s) are named");
      if (rotation_angle != 0)
        GridTools::rotate(rotation_axis / rotation_axis.norm(), rotation_angle, *mesh);
      GridTools::shift(translation, *mesh);

      Solver::Body body;
      body.name                = body_name;
      body.mesh                = mesh;
      body.component_names     = component_names;
      body.material            = material;
      body.temperature_profile = profile;
      body.boundary_conditions = boundary_conditions;
      body.technology          = element.technology(technology_name);
      body.technology->check_material(*material, prefix + "Element technology");
      if (held_ids_text == "shape default")
        body.held_boundary_ids = shape->default_held_boundary_ids();
      else if (held_ids_text != "none")
        for (const double id : parse_number_list(held_ids_text, prefix + "Held boundary ids"))
          body.held_boundary_ids.insert(static_cast<types::boundary_id>(id));
      return body;
    }


    std::string
    BodyDescription::summary() const
    {
      const std::string mesh = shape->summary();
      return shape_name + ", " + material_name + (mesh.empty() ? "" : "; " + mesh);
    }


    namespace
    {
      void
      declare_names(ParameterHandler &prm)
      {
        const ScopedSubsection scope(prm, "Bodies");
        prm.declare_entry("Names", "iceberg", Patterns::Anything(),
                          "The bodies of the scenario, comma-separated; each is described in "
                          "subsection 'Bodies/<name>'. Bodies share no nodes: they interact "
                          "through contact interfaces ('Contact/Interfaces').");
        prm.declare_entry("Maximum elements", "0", Patterns::Double(0),
                          "Largest number of elements of all bodies together, checked "
                          "before any mesh is built (from each shape's size and element "
                          "size). 0: as many as the memory this machine has available "
                          "holds (MemAvailable of /proc/meminfo, at the resident memory per "
                          "element measured in doc/benchmarks.md); set it on a cluster, "
                          "where the ranks of several machines share the mesh.");
      }

      std::vector<std::string>
      checked_names(const std::string &text)
      {
        const auto names = Utilities::split_string_list(text);
        const std::string entry = "Bodies/Names";
        if (names.empty())
          throw InputError(entry, "name at least one body");
        for (const std::string &name : names)
          if (name == "all" || name.find('/') != std::string::npos)
            throw InputError(entry, "'" + name + "' cannot name a body ('all' and '/' are reserved)");
        if (std::set<std::string>(names.begin(), names.end()).size() != names.size())
          throw InputError(entry, "names a body twice");
        return names;
      }
    } // namespace


    std::vector<std::string>
    body_names(const std::string &input, const bool is_file)
    {
      ParameterHandler prm;
      declare_names(prm);
      if (is_file)
        prm.parse_input(input, "", /*skip_undefined=*/true);
      else
        prm.parse_input_from_string(input, "", /*skip_undefined=*/true);
      prm.enter_subsection("Bodies");
      const std::string names = prm.get("Names");
      prm.leave_subsection();
      return checked_names(names);
    }


    void
    declare_bodies(ParameterHandler &prm, const std::vector<std::string> &names)
    {
      declare_names(prm);
      const ScopedSubsection scope(prm, "Bodies");
      for (const std::string &name : names)
        {
          const ScopedSubsection body(prm, name);
          BodyDescription::declare_parameters(prm);
        }
    }
  } // namespace Collision
} // namespace IceImpact
