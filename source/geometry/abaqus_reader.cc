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
      };
      /**
       * Read a deck of 8-node bricks, or (@p shells) of 4-node shells; any
       * other element type is refused at its *ELEMENT line.
       */
      Deck
      parse_deck(const std::string &file, const bool shells)
      {
      MeshText text(file);
      Deck     deck;
      auto &node_index = deck.node_index;
      auto &points = deck.points;
      auto &elements = deck.elements;
      auto &element_number = deck.element_number;
      auto &element_index = deck.element_index;
      auto &element_sets = deck.element_sets;
      auto &set_display_name = deck.set_display_name;
      auto &element_line_sets = deck.element_line_sets;
      auto &section_sets = deck.section_sets;
      auto &surfaces = deck.surfaces;
      unsigned int n_parts = 0;
      const unsigned int n_corners = shells ? 4 : 8;
      bool awaiting_thickness = false;

      const auto add_to_set = [&](const std::string &name, const long element) {
        const std::string key = upper(name);
        if (!set_display_name.count(key))
          set_display_name[key] = name;
        element_sets[key].push_back(element);
      };

      Keyword     keyword;
      std::string line, pending;
      bool        in_keyword = false;
      while (text.next(line))
        {
          if (line.compare(0, 2, "**") == 0 || trimmed(line).empty())
            continue;
          if (line[0] == '*')
            {
              keyword    = parse_keyword(line);
              in_keyword = true;
              pending.clear();
              if (keyword.name == "INCLUDE")
                text.fail("*INCLUDE is not read: paste the included file into the deck");
              else if (keyword.name == "PART")
                {
                  if (++n_parts > 1)
                    text.fail("a deck of several parts is not read: write a flat input or one part "
                              "per file (each file a body, placed by 'Placement')");
                }
              else if (keyword.name == "ELEMENT")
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
                  if (!set.empty() &&
                      std::find(element_line_sets.begin(), element_line_sets.end(), upper(set)) ==
                        element_line_sets.end())
                    {
                      element_line_sets.push_back(upper(set));
                      set_display_name.emplace(upper(set), set);
                    }
                }
              else if (keyword.name == "SOLID SECTION")
                {
                  const std::string set = upper(keyword.get("ELSET"));
                  if (set.empty())
                    text.fail("*SOLID SECTION without ELSET");
                  section_sets.push_back(set);
                }
              else if (keyword.name == "SHELL SECTION")
                {
                  const std::string set = upper(keyword.get("ELSET"));
                  if (set.empty())
                    text.fail("*SHELL SECTION without ELSET");
                  const std::string offset = upper(keyword.get("OFFSET"));
                  Deck::ShellSection section{set, 0, 0};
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
              else if (keyword.name == "NSET")
                {
                  if (keyword.get("NSET").empty())
                    text.fail("*NSET without NSET=");
                  deck.node_sets.push_back({keyword.get("NSET"), {}});
                }
              else if (keyword.name == "SURFACE")
                {
                  const std::string type = upper(keyword.get("TYPE"));
                  if (!type.empty() && type != "ELEMENT")
                    text.fail("*SURFACE of TYPE=" + type + " is not read: define surfaces by element faces");
                  surfaces.push_back({keyword.get("NAME"), {}});
                }
              continue;
            }
          if (!in_keyword)
            text.fail("data before the first keyword");

          if (keyword.name == "SHELL SECTION" && awaiting_thickness)
            {
              // The first data line: thickness[, integration points].
              const auto f = fields(line);
              try
                {
                  deck.shell_sections.back().thickness = std::stod(f.at(0));
                }
              catch (const std::exception &)
                {
                  text.fail("cannot read the shell thickness from '" + line + "'");
                }
              if (!(deck.shell_sections.back().thickness > 0))
                text.fail("the shell thickness must be positive: '" + line + "'");
              awaiting_thickness = false;
            }
          else if (keyword.name == "NSET")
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
          else if (keyword.name == "NODE")
            {
              const auto f = fields(line);
              if (f.size() < 4)
                text.fail("a node needs its number and three coordinates: '" + line + "'");
              try
                {
                  const long number = std::stol(f[0]);
                  if (!node_index.emplace(number, points.size()).second)
                    text.fail("node " + f[0] + " is defined twice");
                  points.emplace_back(std::stod(f[1]), std::stod(f[2]), std::stod(f[3]));
                }
              catch (const std::logic_error &)
                {
                  text.fail("cannot read a node from '" + line + "'");
                }
            }
          else if (keyword.name == "ELEMENT")
            {
              // An element's nodes may continue on the next line after a comma.
              pending += line;
              if (trimmed(line).back() == ',' && fields(pending).size() < n_corners + 1)
                continue;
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
              if (!element_index.emplace(number, elements.size()).second)
                text.fail("element " + f[0] + " is defined twice");
              elements.push_back(nodes);
              element_number.push_back(number);
              if (!keyword.get("ELSET").empty())
                add_to_set(keyword.get("ELSET"), number);
            }
          else if (keyword.name == "ELSET")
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
                }
              else
                for (const std::string &item : f)
                  if (!item.empty() && std::isdigit(static_cast<unsigned char>(item[0])))
                    add_to_set(set, std::stol(item));
                  else if (element_sets.count(upper(item)))
                    for (const long e : std::vector<long>(element_sets[upper(item)]))
                      add_to_set(set, e);
                  else
                    text.fail("*ELSET " + set + " names the element set '" + item +
                              "', which is not defined before it");
            }
          else if (keyword.name == "SURFACE")
            {
              const auto f = fields(line);
              if (f.size() != 2 || f[1].size() != 2 || std::toupper(f[1][0]) != 'S' || f[1][1] < '1' ||
                  f[1][1] > '6')
                text.fail("a surface line is 'element or element set, S1-S6': '" + line + "'");
              surfaces.back().second.push_back({f[0], f[1][1] - '1'});
            }
          else if (keyword.name == "INSTANCE")
            text.fail("an instance placed by translation or rotation is not read: place the body "
                      "with 'Placement' instead");
        }

      return deck;
      }
    } // namespace


    ImportedMesh
    read_abaqus(const std::string &file)
    {
      Deck        deck = parse_deck(file, /*shells=*/false);
      const auto &node_index = deck.node_index;
      const auto &elements = deck.elements;
      const auto &element_number = deck.element_number;
      const auto &element_index = deck.element_index;
      auto       &element_sets = deck.element_sets;
      auto       &set_display_name = deck.set_display_name;
      const auto &element_line_sets = deck.element_line_sets;
      const auto &section_sets = deck.section_sets;
      const auto &surfaces = deck.surfaces;
      ImportedMesh mesh;
      mesh.file     = file;
      mesh.vertices = deck.points;
      const auto node = [&](const long element, const long number) {
        const auto i = node_index.find(number);
        if (i == node_index.end())
          throw MeshFileError("mesh file '" + file + "': element " + std::to_string(element) +
                              " uses node " + std::to_string(number) + ", which the file does not define");
        return i->second;
      };
      const auto cell_of = [&](const long number, const std::string &set) {
        const auto i = element_index.find(number);
        if (i == element_index.end())
          throw MeshFileError("mesh file '" + file + "': the set '" + set + "' holds element " +
                              std::to_string(number) + ", which the file does not define");
        return i->second;
      };

      // Parts: the sections' element sets (what Abaqus gives a material),
      // else the element sets of the *ELEMENT lines.
      const std::vector<std::string> &parts = section_sets.empty() ? element_line_sets : section_sets;
      std::vector<int>                part(elements.size(), parts.empty() ? 0 : -1);
      if (!parts.empty())
        mesh.part_names.clear();
      for (const std::string &set : parts)
        {
          if (!element_sets.count(set))
            throw MeshFileError("mesh file '" + file + "': the section's element set '" + set +
                                "' is not defined");
          for (const long e : element_sets[set])
            {
              const unsigned int c = cell_of(e, set_display_name[set]);
              if (part[c] >= 0)
                throw MeshFileError("mesh file '" + file + "': element " + std::to_string(e) +
                                    " is in the element sets '" + mesh.part_names[part[c]] + "' and '" +
                                    set_display_name[set] + "': a cell has one component");
              part[c] = mesh.part_names.size();
            }
          mesh.part_names.push_back(set_display_name[set]);
        }
      static constexpr unsigned int brick_order[8] = {0, 1, 3, 2, 4, 5, 7, 6};
      for (std::size_t c = 0; c < elements.size(); ++c)
        {
          if (part[c] < 0)
            throw MeshFileError("mesh file '" + file + "': element " + std::to_string(element_number[c]) +
                                " is in none of the element sets that are the components (" +
                                (section_sets.empty() ? "those of the *ELEMENT lines" :
                                                        "those of the *SOLID SECTION lines") +
                                ")");
          ImportedMesh::Cell cell;
          for (unsigned int i = 0; i < 8; ++i)
            cell.vertices[i] = node(element_number[c], elements[c][brick_order[i]]);
          cell.part        = part[c];
          cell.file_number = element_number[c];
          mesh.cells.push_back(cell);
        }

      // Surfaces: boundary ids 1, 2, ... in the order of the file.
      for (std::size_t s = 0; s < surfaces.size(); ++s)
        {
          if (s + 1 > 254)
            throw MeshFileError("mesh file '" + file + "' defines more than 254 surfaces, the most "
                                "boundary ids the parameter file can name");
          mesh.boundary_names.push_back(std::to_string(s + 1) + " (" + surfaces[s].first + ")");
          for (const auto &[target, face] : surfaces[s].second)
            {
              std::vector<long> targets;
              if (std::isdigit(static_cast<unsigned char>(target[0])))
                targets.push_back(std::stol(target));
              else if (element_sets.count(upper(target)))
                targets = element_sets[upper(target)];
              else
                throw MeshFileError("mesh file '" + file + "': the surface '" + surfaces[s].first +
                                    "' names the element set '" + target + "', which is not defined");
              for (const long e : targets)
                {
                  const unsigned int           c = cell_of(e, target);
                  ImportedMesh::BoundaryFace f;
                  for (unsigned int i = 0; i < 4; ++i)
                    f.vertices[i] = node(e, elements[c][brick_face[face][i]]);
                  f.id = s + 1;
                  mesh.boundary_faces.push_back(f);
                }
            }
        }
      return mesh;
    }
    ShellModel
    read_abaqus_shells(const std::string &file)
    {
      Deck       deck = parse_deck(file, /*shells=*/true);
      ShellModel model;
      model.file     = file;
      model.vertices = deck.points;
      const auto node = [&](const long element, const long number) {
        const auto i = deck.node_index.find(number);
        if (i == deck.node_index.end())
          throw MeshFileError("mesh file '" + file + "': element " + std::to_string(element) + " uses node " +
                              std::to_string(number) + ", which the file does not define");
        return i->second;
      };

      // Parts: the shell sections' element sets (each with its thickness),
      // else the element sets of the *ELEMENT lines (thickness from the
      // parameter file).
      std::vector<std::string> parts;
      for (const auto &section : deck.shell_sections)
        parts.push_back(section.set);
      if (parts.empty())
        parts = deck.element_line_sets;
      std::vector<int> part(deck.elements.size(), parts.empty() ? 0 : -1);
      if (!parts.empty())
        model.part_names.clear();
      for (std::size_t p = 0; p < parts.size(); ++p)
        {
          const auto set = deck.element_sets.find(parts[p]);
          if (set == deck.element_sets.end())
            throw MeshFileError("mesh file '" + file + "': the section's element set '" + parts[p] +
                                "' is not defined");
          for (const long e : set->second)
            {
              const auto c = deck.element_index.find(e);
              if (c == deck.element_index.end())
                throw MeshFileError("mesh file '" + file + "': the set '" + deck.set_display_name[parts[p]] +
                                    "' holds element " + std::to_string(e) + ", which the file does not define");
              if (part[c->second] >= 0)
                throw MeshFileError("mesh file '" + file + "': element " + std::to_string(e) +
                                    " is in the element sets '" + model.part_names[part[c->second]] + "' and '" +
                                    deck.set_display_name[parts[p]] + "': a shell has one part");
              part[c->second] = p;
            }
          model.part_names.push_back(deck.set_display_name[parts[p]]);
        }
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
            shell.vertices[i] = node(deck.element_number[c], deck.elements[c][i]);
          shell.part        = part[c];
          shell.file_number = deck.element_number[c];
          model.shells.push_back(shell);
        }

      // Node sets tag the free edges whose both nodes they hold.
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
            throw MeshFileError("mesh file '" + file + "' defines more than 252 node sets, more than the "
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
      return model;
    }

  } // namespace Geometry
} // namespace IceImpact
