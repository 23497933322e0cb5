#include <ice_impact/geometry/imported_mesh.h>
#include <ice_impact/geometry/shell_model.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "mesh_text.h"

namespace IceImpact
{
  namespace Geometry
  {
    namespace
    {
      /** Names of Gmsh element types that a hexahedral mesh must not hold. */
      std::string
      gmsh_type_name(const int type)
      {
        static const std::map<int, std::string> names = {
          {2, "3-node triangle"},   {4, "4-node tetrahedron"},  {6, "6-node prism"},
          {7, "5-node pyramid"},    {9, "6-node triangle"},     {10, "9-node quadrilateral"},
          {11, "10-node tetrahedron"}, {12, "27-node hexahedron"}, {13, "18-node prism"},
          {14, "14-node pyramid"},  {16, "8-node quadrilateral"}, {17, "20-node hexahedron"},
          {18, "15-node prism"},    {19, "13-node pyramid"}};
        const auto name = names.find(type);
        return name == names.end() ? "Gmsh element type " + std::to_string(type) :
                                     name->second + " (Gmsh element type " + std::to_string(type) + ")";
      }

      /**
       * What a Gmsh element type is in a mesh of hexahedra (@p shells false:
       * cells 8-node hexahedra, faces quadrilaterals) or of shells (cells
       * quadrilaterals, edges lines): its dimension there (-1: ignored, 0:
       * refused) and its nodes.
       */
      std::pair<int, int>
      element_role(const int type, const bool shells)
      {
        if (shells)
          return type == 3 ? std::pair{2, 4} : type == 1 ? std::pair{1, 2} : type == 15 ? std::pair{-1, 1} : std::pair{0, 0};
        return type == 5  ? std::pair{3, 8} :
               type == 3  ? std::pair{2, 4} :
               type == 15 ? std::pair{-1, 1} :
               type == 1  ? std::pair{-1, 2} :
               type == 8  ? std::pair{-1, 3} :
                            std::pair{0, 0};
      }

      /** What one element of the file is to the mesh. */
      struct Element
      {
        int                        dim; // 3 hexahedron, 2 quadrilateral, 1 line
        unsigned long              number;
        int                        physical; // 0: none
        std::vector<unsigned long> nodes;
      };

      struct GmshContent
      {
        std::map<std::pair<int, int>, std::string> physical_names; // (dim, tag)
        std::map<std::pair<int, int>, std::vector<int>> entity_physicals; // (dim, entity)
        std::unordered_map<unsigned long, unsigned int> node_index;
        std::vector<dealii::Point<3>> points;
        std::vector<Element>          elements;
      };

      void
      read_physical_names(MeshText &text, GmshContent &content)
      {
        unsigned long n;
        text.values(text.require("the number of physical names"), &n, 1, "the number of physical names");
        for (unsigned long i = 0; i < n; ++i)
          {
            const std::string line = text.require("a physical name");
            std::istringstream s(line);
            int dim, tag;
            if (!(s >> dim >> tag))
              text.fail("cannot read a physical name's dimension and tag from '" + line + "'");
            const auto open = line.find('"'), close = line.rfind('"');
            if (open == std::string::npos || close == open)
              text.fail("a physical name must be quoted: '" + line + "'");
            content.physical_names[{dim, tag}] = line.substr(open + 1, close - open - 1);
          }
      }

      /** $Entities of format 4.1: the physical tags of each entity. */
      void
      read_entities(MeshText &text, GmshContent &content)
      {
        unsigned long n[4];
        text.values(text.require("the numbers of entities"), n, 4, "the numbers of points, curves, surfaces, volumes");
        for (int dim = 0; dim < 4; ++dim)
          for (unsigned long i = 0; i < n[dim]; ++i)
            {
              const std::string  line = text.require("an entity");
              std::istringstream s(line);
              int                tag;
              double             box[6];
              s >> tag;
              for (int k = 0; k < (dim == 0 ? 3 : 6); ++k)
                s >> box[k];
              unsigned long n_physical = 0;
              s >> n_physical;
              std::vector<int> physicals(n_physical);
              for (int &p : physicals)
                s >> p;
              if (!s)
                text.fail("cannot read the entity from '" + line + "'");
              content.entity_physicals[{dim, tag}] = physicals;
            }
      }

      void
      read_nodes(MeshText &text, GmshContent &content, const bool v4)
      {
        const auto add = [&](const unsigned long tag, const dealii::Point<3> &x) {
          if (!content.node_index.emplace(tag, content.points.size()).second)
            text.fail("node " + std::to_string(tag) + " is defined twice");
          content.points.push_back(x);
        };
        if (!v4)
          {
            unsigned long n;
            text.values(text.require("the number of nodes"), &n, 1, "the number of nodes");
            for (unsigned long i = 0; i < n; ++i)
              {
                double             v[4];
                text.values(text.require("a node"), v, 4, "a node number and its coordinates");
                add(static_cast<unsigned long>(v[0]), dealii::Point<3>(v[1], v[2], v[3]));
              }
            return;
          }
        unsigned long header[4];
        text.values(text.require("the node blocks' header"), header, 4, "the node blocks' header");
        for (unsigned long block = 0; block < header[0]; ++block)
          {
            long b[4];
            text.values(text.require("a node block"), b, 4, "a node block's header");
            if (b[2] != 0)
              text.fail("parametric nodes are not read: save the mesh without them (Mesh.SaveParametric = 0)");
            std::vector<unsigned long> tags(b[3]);
            for (auto &tag : tags)
              text.values(text.require("a node tag"), &tag, 1, "a node tag");
            for (const auto tag : tags)
              {
                double x[3];
                text.values(text.require("node coordinates"), x, 3, "node coordinates");
                add(tag, dealii::Point<3>(x[0], x[1], x[2]));
              }
          }
      }

      void
      read_elements(MeshText &text, GmshContent &content, const bool v4, const bool shells)
      {
        const auto add = [&](const int type, const unsigned long number, const int physical,
                             std::istringstream &s, const std::string &line) {
          const auto [dim, n_nodes] = element_role(type, shells);
          if (dim == 0)
            text.fail("element " + std::to_string(number) + " is a " + gmsh_type_name(type) +
                      (shells ? ": a shell mesh must hold 4-node quadrilaterals (and lines for its "
                                "edges) only" :
                                ": a mesh file must hold 8-node hexahedra (and 4-node quadrilaterals "
                                "for its boundary) only"));
          Element e{dim, number, physical, std::vector<unsigned long>(n_nodes)};
          for (auto &node : e.nodes)
            if (!(s >> node))
              text.fail("cannot read the nodes of element " + std::to_string(number) + " from '" + line + "'");
          if (e.dim > 0)
            content.elements.push_back(std::move(e));
        };
        if (!v4)
          {
            unsigned long n;
            text.values(text.require("the number of elements"), &n, 1, "the number of elements");
            for (unsigned long i = 0; i < n; ++i)
              {
                const std::string  line = text.require("an element");
                std::istringstream s(line);
                unsigned long      number;
                int                type, n_tags;
                if (!(s >> number >> type >> n_tags))
                  text.fail("cannot read an element from '" + line + "'");
                std::vector<int> tags(n_tags);
                for (int &t : tags)
                  s >> t;
                add(type, number, n_tags > 0 ? tags[0] : 0, s, line);
              }
            return;
          }
        unsigned long header[4];
        text.values(text.require("the element blocks' header"), header, 4, "the element blocks' header");
        for (unsigned long block = 0; block < header[0]; ++block)
          {
            long b[4];
            text.values(text.require("an element block"), b, 4, "an element block's header");
            const auto physicals = content.entity_physicals.find({int(b[0]), int(b[1])});
            int        physical  = 0;
            if (physicals != content.entity_physicals.end() && !physicals->second.empty())
              {
                if (physicals->second.size() > 1 && b[0] >= 1)
                  text.fail("the " + std::string(b[0] == 3 ? "volume" : b[0] == 2 ? "surface" : "curve") + " entity " +
                            std::to_string(b[1]) + " belongs to the physical groups " +
                            std::to_string(physicals->second[0]) + " and " +
                            std::to_string(physicals->second[1]) +
                            ": a cell has one component and a face or edge one boundary id");
                physical = physicals->second[0];
              }
            for (long i = 0; i < b[3]; ++i)
              {
                const std::string  line = text.require("an element");
                std::istringstream s(line);
                unsigned long      number;
                s >> number;
                add(int(b[2]), number, physical, s, line);
              }
          }
      }

      /** Skip to the line "$End<section>". */
      void
      skip_section(MeshText &text, const std::string &section)
      {
        std::string line;
        while (text.next(line))
          if (line == "$End" + section)
            return;
        text.fail("section $" + section + " has no $End" + section);
      }
    } // namespace


    namespace
    {
      GmshContent
      parse_gmsh(const std::string &file, const bool shells)
      {
      MeshText    text(file);
      GmshContent content;
      bool        v4 = false, format_seen = false;
      std::string line;
      while (text.next(line))
        {
          if (line.empty())
            continue;
          if (line[0] != '$')
            text.fail("expected a section ($Nodes, $Elements, ...), found '" + line + "'");
          const std::string section = line.substr(1);
          if (section == "MeshFormat")
            {
              const std::string  format = text.require("the format version");
              std::istringstream s(format);
              double             version;
              int                file_type;
              if (!(s >> version >> file_type))
                text.fail("cannot read the format version from '" + format + "'");
              if (file_type != 0)
                text.fail("binary Gmsh files are not read: save the mesh as ASCII (Mesh.Binary = 0)");
              if (!(version >= 2 && version < 3) && version != 4.1)
                text.fail("Gmsh format " + format.substr(0, format.find(' ')) +
                          " is not read: save the mesh in format 4.1 or 2.2 (Mesh.MshFileVersion)");
              v4          = version > 4;
              format_seen = true;
            }
          else if (!format_seen)
            text.fail("the file does not begin with $MeshFormat: not a Gmsh mesh file");
          else if (section == "PhysicalNames")
            read_physical_names(text, content);
          else if (section == "Entities")
            read_entities(text, content);
          else if (section == "PartitionedEntities")
            text.fail("partitioned Gmsh meshes are not read: save the mesh unpartitioned");
          else if (section == "Nodes")
            read_nodes(text, content, v4);
          else if (section == "Elements")
            read_elements(text, content, v4, shells);
          // Each reader stops after its data; other sections are skipped whole.
          skip_section(text, section);
        }
      if (!format_seen)
        text.fail("the file is empty or not a Gmsh mesh file");
      return content;
      }

      /** Index of @p node of element @p e among the file's points. */
      unsigned int
      node_index(const GmshContent &content, const std::string &file, const Element &e, const unsigned long node)
      {
        const auto i = content.node_index.find(node);
        if (i == content.node_index.end())
          throw MeshFileError("mesh file '" + file + "': element " + std::to_string(e.number) +
                              " uses node " + std::to_string(node) + ", which the file does not define");
        return i->second;
      }

      std::string
      physical_name(const GmshContent &content, const int dim, const int tag, const std::string &fallback)
      {
        const auto name = content.physical_names.find({dim, tag});
        return name != content.physical_names.end() ? name->second : fallback;
      }

      void
      check_boundary_tag(const std::string &file, const int tag, const std::string &what)
      {
        if (tag < 0 || tag > 254)
          throw MeshFileError("mesh file '" + file + "': the physical " + what + " tag " + std::to_string(tag) +
                              " cannot be a boundary id, which lie in 0-254: renumber the physical " + what);
      }
    } // namespace


    ImportedMesh
    read_gmsh(const std::string &file)
    {
      GmshContent content = parse_gmsh(file, /*shells=*/false);

      ImportedMesh mesh;
      mesh.file        = file;
      mesh.vertices    = content.points;
      const auto index = [&](const Element &e, const unsigned long node) {
        return node_index(content, file, e, node);
      };

      // Physical volumes in the order of their tags are the parts.
      std::set<int> volumes;
      for (const Element &e : content.elements)
        if (e.dim == 3 && e.physical != 0)
          volumes.insert(e.physical);
      std::map<int, unsigned int> part_of;
      if (!volumes.empty())
        {
          mesh.part_names.clear();
          for (const int tag : volumes)
            {
              part_of[tag] = mesh.part_names.size();
              mesh.part_names.push_back(physical_name(content, 3, tag, "volume " + std::to_string(tag)));
            }
        }
      std::set<int> surfaces;
      // Gmsh numbers hexahedra and quadrilaterals as VTK does: the bottom
      // face counter-clockwise, then the top; deal.II's order is lexicographic.
      static constexpr unsigned int hex_order[8] = {0, 1, 3, 2, 4, 5, 7, 6};
      static constexpr unsigned int quad_order[4] = {0, 1, 3, 2};
      for (const Element &e : content.elements)
        if (e.dim == 3)
          {
            if (!volumes.empty() && e.physical == 0)
              throw MeshFileError("mesh file '" + file + "': hexahedron " + std::to_string(e.number) +
                                  " belongs to no physical volume, while others do: every cell "
                                  "needs its component");
            ImportedMesh::Cell cell;
            for (unsigned int i = 0; i < 8; ++i)
              cell.vertices[i] = index(e, e.nodes[hex_order[i]]);
            cell.part        = volumes.empty() ? 0 : part_of[e.physical];
            cell.file_number = e.number;
            mesh.cells.push_back(cell);
          }
        else if (e.physical != 0)
          {
            check_boundary_tag(file, e.physical, "surface");
            ImportedMesh::BoundaryFace face;
            for (unsigned int i = 0; i < 4; ++i)
              face.vertices[i] = index(e, e.nodes[quad_order[i]]);
            face.id = e.physical;
            mesh.boundary_faces.push_back(face);
            surfaces.insert(e.physical);
          }
      for (const int tag : surfaces)
        {
          const std::string name = physical_name(content, 2, tag, "");
          mesh.boundary_names.push_back(std::to_string(tag) + (name.empty() ? "" : " (" + name + ")"));
        }
      return mesh;
    }
    ShellModel
    read_gmsh_shells(const std::string &file)
    {
      GmshContent content = parse_gmsh(file, /*shells=*/true);
      ShellModel  model;
      model.file     = file;
      model.vertices = content.points;

      std::set<int> surfaces, curves;
      for (const Element &e : content.elements)
        if (e.dim == 2 && e.physical != 0)
          surfaces.insert(e.physical);
      std::map<int, unsigned int> part_of;
      if (!surfaces.empty())
        {
          model.part_names.clear();
          for (const int tag : surfaces)
            {
              part_of[tag] = model.part_names.size();
              model.part_names.push_back(physical_name(content, 2, tag, "surface " + std::to_string(tag)));
            }
        }
      model.part_thickness.assign(model.part_names.size(), std::numeric_limits<double>::quiet_NaN());
      model.part_offset.assign(model.part_names.size(), 0.);
      // Gmsh's quadrilaterals run counter-clockwise, as the shells' corners do.
      for (const Element &e : content.elements)
        if (e.dim == 2)
          {
            if (!surfaces.empty() && e.physical == 0)
              throw MeshFileError("mesh file '" + file + "': quadrilateral " + std::to_string(e.number) +
                                  " belongs to no physical surface, while others do: every shell "
                                  "needs its part (and thickness)");
            ShellModel::Shell shell;
            for (unsigned int i = 0; i < 4; ++i)
              shell.vertices[i] = node_index(content, file, e, e.nodes[i]);
            shell.part        = surfaces.empty() ? 0 : part_of[e.physical];
            shell.file_number = e.number;
            model.shells.push_back(shell);
          }
        else if (e.dim == 1 && e.physical != 0)
          {
            check_boundary_tag(file, e.physical, "curve");
            model.edges.push_back({{node_index(content, file, e, e.nodes[0]), node_index(content, file, e, e.nodes[1])},
                                   static_cast<dealii::types::boundary_id>(e.physical)});
            curves.insert(e.physical);
          }
      for (const int tag : curves)
        {
          const std::string name = physical_name(content, 1, tag, "");
          model.edge_names.push_back(std::to_string(tag) + (name.empty() ? "" : " (" + name + ")"));
        }
      return model;
    }

  } // namespace Geometry
} // namespace IceImpact
