#include <ice_impact/geometry/imported_mesh.h>

#include <algorithm>
#include <cctype>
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

      /** Corners of the faces S1-S6 of an 8-node brick (Abaqus numbering, from 0). */
      constexpr unsigned int brick_face[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                                                 {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}};
    } // namespace


    ImportedMesh
    read_abaqus(const std::string &file)
    {
      MeshText text(file);

      std::unordered_map<long, unsigned int>   node_index;
      std::vector<dealii::Point<3>>            points;
      std::vector<std::array<long, 8>>         elements; // Abaqus node numbers
      std::vector<long>                        element_number;
      std::unordered_map<long, unsigned int>   element_index;
      std::map<std::string, std::vector<long>> element_sets; // upper-case names
      std::map<std::string, std::string>       set_display_name;
      std::vector<std::string>                 element_line_sets, section_sets;
      std::vector<std::pair<std::string, std::vector<std::pair<std::string, int>>>> surfaces;
      unsigned int                             n_parts = 0;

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
                  if (!is_hexahedron(type))
                    text.fail("element type " + type +
                              " is not a hexahedron: a mesh file must hold 8-node bricks "
                              "(C3D8, C3D8R, C3D8I, C3D8H, C3D8RH, SC8R) only");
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

          if (keyword.name == "NODE")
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
              if (trimmed(line).back() == ',' && fields(pending).size() < 9)
                continue;
              const auto f = fields(pending);
              pending.clear();
              if (f.size() != 9)
                text.fail("an 8-node brick needs its number and 8 nodes: '" + line + "'");
              std::array<long, 8> nodes;
              long                number;
              try
                {
                  number = std::stol(f[0]);
                  for (unsigned int i = 0; i < 8; ++i)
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

      ImportedMesh mesh;
      mesh.file     = file;
      mesh.vertices = std::move(points);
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
  } // namespace Geometry
} // namespace IceImpact
