#include <ice_impact/geometry/imported_mesh.h>
#include <ice_impact/geometry/shell_model.h>

#include <algorithm>
#include <cctype>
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
      std::string
      upper(std::string text)
      {
        for (char &c : text)
          c = std::toupper(static_cast<unsigned char>(c));
        return text;
      }

      std::string
      trimmed(const std::string &text)
      {
        const auto begin = text.find_first_not_of(" \t");
        if (begin == std::string::npos)
          return "";
        return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
      }

      std::vector<std::string>
      fields(const std::string &line)
      {
        std::vector<std::string> result;
        std::istringstream       s(line);
        std::string              field;
        while (std::getline(s, field, ','))
          result.push_back(trimmed(field));
        if (!result.empty() && result.back().empty())
          result.pop_back();
        return result;
      }

      /** A keyword line "*Element, type=C3D8R, elset=Hull": its name and parameters. */
      struct Keyword
      {
        std::string                        name; // upper case
        std::map<std::string, std::string> parameters; // upper-case keys

        std::string
        get(const std::string &key) const
        {
          const auto p = parameters.find(key);
          return p == parameters.end() ? "" : p->second;
        }
      };

      Keyword
      parse_keyword(const std::string &line)
      {
        const auto parts = fields(line.substr(1));
        Keyword    keyword;
        keyword.name = upper(parts.empty() ? "" : parts[0]);
        for (std::size_t i = 1; i < parts.size(); ++i)
          {
            const auto equal = parts[i].find('=');
            keyword.parameters[upper(trimmed(parts[i].substr(0, equal)))] =
              equal == std::string::npos ? "" : trimmed(parts[i].substr(equal + 1));
          }
        return keyword;
      }

      /** Solid hexahedra of Abaqus (continuum shells are hexahedra too). */
      bool
      is_hexahedron(const std::string &type)
      {
        static const std::set<std::string> types = {"C3D8", "C3D8R", "C3D8I", "C3D8H", "C3D8RH",
                                                    "C3D8IH", "C3D8T", "C3D8RT", "SC8R"};
        return types.count(type) > 0;
      }

      /** Abaqus's 4-node shells (and continuum shells of 4 nodes' midsurface). */
      bool
      is_quadrilateral_shell(const std::string &type)
      {
        static const std::set<std::string> types = {"S4", "S4R", "S4R5", "S4RS", "S4RSW", "S4T", "S4RT"};
        return types.count(type) > 0;
      }

      /** Corners of the faces S1-S6 of an 8-node brick (Abaqus numbering, from 0). */
      constexpr unsigned int brick_face[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                                                 {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};

      /** What a deck holds that a mesh needs, in the file's numbers and names. */
      struct Deck
      {
        std::string                              file;
        std::unordered_map<long, unsigned int>   node_index;
        std::vector<dealii::Point<3>>            points;
        std::vector<std::vector<long>>           elements; // Abaqus node numbers
        std::vector<long>                        element_number;
        std::unordered_map<long, unsigned int>   element_index;
        std::map<std::string, std::vector<long>> element_sets; // upper-case names
        std::map<std::string, std::string>       set_display_name;
        std::vector<std::string>                 element_line_sets, section_sets;
        struct ShellSection
        {
          std::string set;
          double      thickness = 0, offset = 0;
        };
        std::vector<ShellSection>                                                     shell_sections;
        std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>> surfaces;
        std::vector<std::pair<std::string, std::vector<long>>>                        node_sets;

        /** The index of node @p number, which element @p element uses. */
        unsigned int
        node(const long element, const long number) const
        {
          const auto i = node_index.find(number);
          if (i == node_index.end())
            throw MeshFileError("mesh file '" + file + "': element " + std::to_string(element) + " uses node " +
                                std::to_string(number) + ", which the file does not define");
          return i->second;
        }

        /** The index of element @p number, which the set @p set holds. */
        unsigned int
        element(const long number, const std::string &set) const
        {
          const auto i = element_index.find(number);
          if (i == element_index.end())
            throw MeshFileError("mesh file '" + file + "': the set '" + set + "' holds element " +
                                std::to_string(number) + ", which the file does not define");
          return i->second;
        }

        /**
         * The part of every element from the element sets @p parts (upper
         * case), each element in one; -1 where in none, all 0 if @p parts is
         * empty. The sets' names go to @p names (replaced unless @p parts is
         * empty); @p one_part says what an element in two sets breaks.
         */
        std::vector<int>
        parts_of_elements(const std::vector<std::string> &parts, std::vector<std::string> &names,
                          const std::string &one_part)
        {
          std::vector<int> part(elements.size(), parts.empty() ? 0 : -1);
          if (!parts.empty())
            names.clear();
          for (const std::string &set : parts)
            {
              if (!element_sets.count(set))
                throw MeshFileError("mesh file '" + file + "': the section's element set '" + set +
                                    "' is not defined");
              for (const long e : element_sets[set])
                {
                  const unsigned int c = element(e, set_display_name[set]);
                  if (part[c] >= 0)
                    throw MeshFileError("mesh file '" + file + "': element " + std::to_string(e) +
                                        " is in the element sets '" + names[part[c]] + "' and '" +
                                        set_display_name[set] + "': " + one_part);
                  part[c] = names.size();
                }
              names.push_back(set_display_name[set]);
            }
          return part;
        }
      };


      /**
       * Reads a deck of 8-node bricks, or of 4-node shells, line by line:
       * a keyword line opens a block (start()), whose data lines the
       * block's reader takes (read()). Any other element type is refused at
       * its *ELEMENT line.
       */
      class DeckParser
      {
      public:
        DeckParser(const std::string &file, const bool shells)
          : text(file)
          , shells(shells)
          , n_corners(shells ? 4 : 8)
        {
          deck.file = file;
        }

        Deck
        parse()
        {
          std::string line;
          while (text.next(line))
            {
              if (line.compare(0, 2, "**") == 0 || trimmed(line).empty())
                continue;
              if (line[0] == '*')
                start(parse_keyword(line));
              else if (!in_keyword)
                text.fail("data before the first keyword");
              else
                read(line);
            }
          return std::move(deck);
        }

      private:
        void
        start(const Keyword &new_keyword)
        {
          keyword    = new_keyword;
          in_keyword = true;
          pending.clear();
          const std::string &name = keyword.name;
          if (name == "INCLUDE")
            text.fail("*INCLUDE is not read: paste the included file into the deck");
          else if (name == "PART" && ++n_parts > 1)
            text.fail("a deck of several parts is not read: write a flat input or one part "
                      "per file (each file a body, placed by 'Placement')");
          else if (name == "ELEMENT")
            start_elements();
          else if (name == "SOLID SECTION")
            deck.section_sets.push_back(required_set("*SOLID SECTION"));
          else if (name == "SHELL SECTION")
            start_shell_section();
          else if (name == "NSET")
            {
              if (keyword.get("NSET").empty())
                text.fail("*NSET without NSET=");
              deck.node_sets.push_back({keyword.get("NSET"), {}});
            }
          else if (name == "SURFACE")
            {
              const std::string type = upper(keyword.get("TYPE"));
              if (!type.empty() && type != "ELEMENT")
                text.fail("*SURFACE of TYPE=" + type + " is not read: define surfaces by element faces");
              deck.surfaces.push_back({keyword.get("NAME"), {}});
            }
        }

        void
        read(const std::string &line)
        {
          const std::string &name = keyword.name;
          if (name == "SHELL SECTION" && awaiting_thickness)
            read_shell_thickness(line);
          else if (name == "NSET")
            read_node_set(line);
          else if (name == "NODE")
            read_node(line);
          else if (name == "ELEMENT")
            read_element(line);
          else if (name == "ELSET")
            read_element_set(line);
          else if (name == "SURFACE")
            read_surface_face(line);
          else if (name == "INSTANCE")
            text.fail("an instance placed by translation or rotation is not read: place the body "
                      "with 'Placement' instead");
        }

        /** The upper-case ELSET of a section keyword @p what, which must have one. */
        std::string
        required_set(const std::string &what) const
        {
          const std::string set = upper(keyword.get("ELSET"));
          if (set.empty())
            text.fail(what + " without ELSET");
          return set;
        }

        void
        start_elements()
        {
          const std::string type = upper(keyword.get("TYPE"));
          if (type.empty())
            text.fail("*ELEMENT without TYPE");
          if (!shells && !is_hexahedron(type))
            text.fail("element type " + type +
                      " is not a hexahedron: a mesh file must hold 8-node bricks "
                      "(C3D8, C3D8R, C3D8I, C3D8H, C3D8RH, SC8R) only");
          if (shells && !is_quadrilateral_shell(type))
            text.fail("element type " + type +
                      " is not a 4-node shell: a shell model must hold quadrilateral "
                      "shells (S4, S4R, S4R5, S4RS, S4RSW, S4T, S4RT) only");
          const std::string set = keyword.get("ELSET");
          auto &            sets = deck.element_line_sets;
          if (!set.empty() && std::find(sets.begin(), sets.end(), upper(set)) == sets.end())
            {
              sets.push_back(upper(set));
              deck.set_display_name.emplace(upper(set), set);
            }
        }

        void
        start_shell_section()
        {
          Deck::ShellSection section{required_set("*SHELL SECTION"), 0, 0};
          const std::string  offset = upper(keyword.get("OFFSET"));
          if (offset == "SPOS" || offset == "SNEG")
            section.offset = offset == "SPOS" ? 0.5 : -0.5;
          else if (!offset.empty())
            try
              {
                section.offset = std::stod(offset);
              }
            catch (const std::logic_error &)
              {
                text.fail("OFFSET must be SPOS, SNEG or a number, not '" + offset + "'");
              }
          deck.shell_sections.push_back(section);
          awaiting_thickness = true;
        }

        /** The first data line of a *SHELL SECTION: thickness[, integration points]. */
        void
        read_shell_thickness(const std::string &line)
        {
          double &thickness = deck.shell_sections.back().thickness;
          try
            {
              thickness = std::stod(fields(line).at(0));
            }
          catch (const std::exception &)
            {
              text.fail("cannot read the shell thickness from '" + line + "'");
            }
          if (!(thickness > 0))
            text.fail("the shell thickness must be positive: '" + line + "'");
          awaiting_thickness = false;
        }

        void
        read_node_set(const std::string &line)
        {
          const auto f = fields(line);
          try
            {
              auto &nodes = deck.node_sets.back().second;
              if (keyword.parameters.count("GENERATE"))
                {
                  const long first = std::stol(f.at(0)), last = std::stol(f.at(1)),
                             step = f.size() > 2 ? std::stol(f[2]) : 1;
                  if (step <= 0 || last < first)
                    text.fail("a GENERATE range is 'first, last[, increment]': '" + line + "'");
                  for (long v = first; v <= last; v += step)
                    nodes.push_back(v);
                }
              else
                for (const std::string &item : f)
                  nodes.push_back(std::stol(item));
            }
          catch (const std::logic_error &)
            {
              text.fail("cannot read the node set from '" + line + "' (node numbers only)");
            }
        }

        void
        read_node(const std::string &line)
        {
          const auto f = fields(line);
          if (f.size() < 4)
            text.fail("a node needs its number and three coordinates: '" + line + "'");
          try
            {
              const long number = std::stol(f[0]);
              if (!deck.node_index.emplace(number, deck.points.size()).second)
                text.fail("node " + f[0] + " is defined twice");
              deck.points.emplace_back(std::stod(f[1]), std::stod(f[2]), std::stod(f[3]));
            }
          catch (const std::logic_error &)
            {
              text.fail("cannot read a node from '" + line + "'");
            }
        }

        void
        read_element(const std::string &line)
        {
          // An element's nodes may continue on the next line after a comma.
          pending += line;
          if (trimmed(line).back() == ',' && fields(pending).size() < n_corners + 1)
            return;
          const auto f = fields(pending);
          pending.clear();
          if (f.size() != n_corners + 1)
            text.fail(std::string(shells ? "a 4-node shell" : "an 8-node brick") + " needs its number and " +
                      std::to_string(n_corners) + " nodes: '" + line + "'");
          std::vector<long> nodes(n_corners);
          long              number;
          try
            {
              number = std::stol(f[0]);
              for (unsigned int i = 0; i < n_corners; ++i)
                nodes[i] = std::stol(f[i + 1]);
            }
          catch (const std::logic_error &)
            {
              text.fail("cannot read an element from '" + line + "'");
            }
          if (!deck.element_index.emplace(number, deck.elements.size()).second)
            text.fail("element " + f[0] + " is defined twice");
          deck.elements.push_back(nodes);
          deck.element_number.push_back(number);
          if (!keyword.get("ELSET").empty())
            add_to_set(keyword.get("ELSET"), number);
        }

        void
        read_element_set(const std::string &line)
        {
          const std::string set = keyword.get("ELSET");
          if (set.empty())
            text.fail("*ELSET without ELSET=");
          const auto f = fields(line);
          if (keyword.parameters.count("GENERATE"))
            {
              long range[3] = {0, 0, 1};
              try
                {
                  for (std::size_t i = 0; i < std::min<std::size_t>(3, f.size()); ++i)
                    range[i] = std::stol(f[i]);
                }
              catch (const std::logic_error &)
                {
                  text.fail("cannot read a GENERATE range from '" + line + "'");
                }
              if (f.size() < 2 || range[2] <= 0 || range[1] < range[0])
                text.fail("a GENERATE range is 'first, last[, increment]': '" + line + "'");
              for (long e = range[0]; e <= range[1]; e += range[2])
                add_to_set(set, e);
              return;
            }
          for (const std::string &item : f)
            if (!item.empty() && std::isdigit(static_cast<unsigned char>(item[0])))
              add_to_set(set, std::stol(item));
            else if (deck.element_sets.count(upper(item)))
              for (const long e : std::vector<long>(deck.element_sets[upper(item)]))
                add_to_set(set, e);
            else
              text.fail("*ELSET " + set + " names the element set '" + item +
                        "', which is not defined before it");
        }

        void
        read_surface_face(const std::string &line)
        {
          const auto f = fields(line);
          if (f.size() != 2 || f[1].size() != 2 || std::toupper(f[1][0]) != 'S' || f[1][1] < '1' ||
              f[1][1] > '6')
            text.fail("a surface line is 'element or element set, S1-S6': '" + line + "'");
          deck.surfaces.back().second.push_back({f[0], f[1][1] - '1'});
        }

        void
        add_to_set(const std::string &name, const long element)
        {
          const std::string key = upper(name);
          deck.set_display_name.emplace(key, name);
          deck.element_sets[key].push_back(element);
        }

        MeshText           text;
        const bool         shells;
        const unsigned int n_corners;
        Deck               deck;
        Keyword            keyword;
        std::string        pending; ///< an *ELEMENT line continued on the next
        bool               in_keyword         = false;
        bool               awaiting_thickness = false;
        unsigned int       n_parts            = 0;
      };


      /** The faces of the deck's *SURFACE blocks as boundary ids 1, 2, ... in the order of the file. */
      void
      add_surfaces(Deck &deck, ImportedMesh &mesh)
      {
        const auto &surfaces = deck.surfaces;
        for (std::size_t s = 0; s < surfaces.size(); ++s)
          {
            if (s + 1 > 254)
              throw MeshFileError("mesh file '" + deck.file + "' defines more than 254 surfaces, the most "
                                  "boundary ids the parameter file can name");
            mesh.boundary_names.push_back(std::to_string(s + 1) + " (" + surfaces[s].first + ")");
            for (const auto &[target, face] : surfaces[s].second)
              {
                std::vector<long> targets;
                if (std::isdigit(static_cast<unsigned char>(target[0])))
                  targets.push_back(std::stol(target));
                else if (deck.element_sets.count(upper(target)))
                  targets = deck.element_sets[upper(target)];
                else
                  throw MeshFileError("mesh file '" + deck.file + "': the surface '" + surfaces[s].first +
                                      "' names the element set '" + target + "', which is not defined");
                for (const long e : targets)
                  {
                    const unsigned int         c = deck.element(e, target);
                    ImportedMesh::BoundaryFace f;
                    for (unsigned int i = 0; i < 4; ++i)
                      f.vertices[i] = deck.node(e, deck.elements[c][brick_face[face][i]]);
                    f.id = s + 1;
                    mesh.boundary_faces.push_back(f);
                  }
              }
          }
      }


      /** Tag the free edges of @p model whose both nodes a node set of @p deck holds: ids 3, 4, ... */
      void
      tag_edges(const Deck &deck, ShellModel &model)
      {
        std::map<std::pair<unsigned int, unsigned int>, unsigned int> edge_count;
        for (const auto &shell : model.shells)
          for (unsigned int i = 0; i < 4; ++i)
            {
              const unsigned int a = shell.vertices[i], b = shell.vertices[(i + 1) % 4];
              ++edge_count[{std::min(a, b), std::max(a, b)}];
            }
        for (std::size_t k = 0; k < deck.node_sets.size(); ++k)
          {
            const unsigned int id = 3 + k;
            if (id > 254)
              throw MeshFileError("mesh file '" + deck.file + "' defines more than 252 node sets, more than the "
                                  "boundary ids 3-254 hold");
            std::set<unsigned int> nodes;
            for (const long v : deck.node_sets[k].second)
              {
                const auto i = deck.node_index.find(v);
                if (i != deck.node_index.end())
                  nodes.insert(i->second);
              }
            bool used = false;
            for (const auto &[edge, n] : edge_count)
              if (n == 1 && nodes.count(edge.first) && nodes.count(edge.second))
                {
                  model.edges.push_back({{edge.first, edge.second}, static_cast<dealii::types::boundary_id>(id)});
                  used = true;
                }
            if (used)
              model.edge_names.push_back(std::to_string(id) + " (" + deck.node_sets[k].first + ")");
          }
      }
    } // namespace


    ImportedMesh
    read_abaqus(const std::string &file)
    {
      Deck         deck = DeckParser(file, /*shells=*/false).parse();
      ImportedMesh mesh;
      mesh.file     = file;
      mesh.vertices = deck.points;

      // Parts: the sections' element sets (what Abaqus gives a material),
      // else the element sets of the *ELEMENT lines.
      const std::vector<int> part =
        deck.parts_of_elements(deck.section_sets.empty() ? deck.element_line_sets : deck.section_sets,
                               mesh.part_names, "a cell has one component");
      static constexpr unsigned int brick_order[8] = {0, 1, 3, 2, 4, 5, 7, 6};
      for (std::size_t c = 0; c < deck.elements.size(); ++c)
        {
          if (part[c] < 0)
            throw MeshFileError("mesh file '" + file + "': element " + std::to_string(deck.element_number[c]) +
                                " is in none of the element sets that are the components (" +
                                (deck.section_sets.empty() ? "those of the *ELEMENT lines" :
                                                             "those of the *SOLID SECTION lines") +
                                ")");
          ImportedMesh::Cell cell;
          for (unsigned int i = 0; i < 8; ++i)
            cell.vertices[i] = deck.node(deck.element_number[c], deck.elements[c][brick_order[i]]);
          cell.part        = part[c];
          cell.file_number = deck.element_number[c];
          mesh.cells.push_back(cell);
        }
      add_surfaces(deck, mesh);
      return mesh;
    }


    ShellModel
    read_abaqus_shells(const std::string &file)
    {
      Deck       deck = DeckParser(file, /*shells=*/true).parse();
      ShellModel model;
      model.file     = file;
      model.vertices = deck.points;

      // Parts: the shell sections' element sets (each with its thickness),
      // else the element sets of the *ELEMENT lines (thickness from the
      // parameter file).
      std::vector<std::string> parts;
      for (const auto &section : deck.shell_sections)
        parts.push_back(section.set);
      if (parts.empty())
        parts = deck.element_line_sets;
      const std::vector<int> part = deck.parts_of_elements(parts, model.part_names, "a shell has one part");
      model.part_thickness.assign(model.part_names.size(), std::numeric_limits<double>::quiet_NaN());
      model.part_offset.assign(model.part_names.size(), 0.);
      for (std::size_t p = 0; p < deck.shell_sections.size(); ++p)
        {
          model.part_thickness[p] = deck.shell_sections[p].thickness;
          model.part_offset[p]    = deck.shell_sections[p].offset;
        }
      for (std::size_t c = 0; c < deck.elements.size(); ++c)
        {
          if (part[c] < 0)
            throw MeshFileError("mesh file '" + file + "': element " + std::to_string(deck.element_number[c]) +
                                " is in no *SHELL SECTION's element set");
          ShellModel::Shell shell;
          for (unsigned int i = 0; i < 4; ++i)
            shell.vertices[i] = deck.node(deck.element_number[c], deck.elements[c][i]);
          shell.part        = part[c];
          shell.file_number = deck.element_number[c];
          model.shells.push_back(shell);
        }
      tag_edges(deck, model);
      return model;
    }

  } // namespace Geometry
} // namespace IceImpact
