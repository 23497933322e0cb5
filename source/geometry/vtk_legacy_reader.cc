#include <ice_impact/geometry/imported_mesh.h>

#include <sstream>

#include "mesh_text.h"
#include "vtk_cells.h"

namespace IceImpact
{
  namespace Geometry
  {
    namespace
    {
      /** The whitespace-separated words of a text file, with their lines for messages. */
      class Words
      {
      public:
        explicit Words(MeshText &text)
          : text(text)
        {}

        /** The next word; false at the end of the file. */
        bool
        next(std::string &word)
        {
          while (!(line >> word))
            {
              std::string l;
              if (!text.next(l))
                return false;
              line = std::istringstream(l);
            }
          return true;
        }

        std::string
        word(const std::string &what)
        {
          std::string w;
          if (!next(w))
            text.fail("the file ends where " + what + " was expected");
          return w;
        }

        double
        number(const std::string &what)
        {
          const std::string w = word(what);
          try
            {
              std::size_t end;
              const double value = std::stod(w, &end);
              if (end == w.size())
                return value;
            }
          catch (const std::logic_error &)
            {}
          text.fail("cannot read " + what + " from '" + w + "'");
        }

        std::vector<double>
        numbers(const std::size_t n, const std::string &what)
        {
          std::vector<double> values(n);
          for (double &v : values)
            v = number(what);
          return values;
        }

        MeshText &text;

      private:
        std::istringstream line;
      };

      /**
       * Skip or keep the data attributes of one CELL_DATA or POINT_DATA
       * section of @p n tuples; the integer array @p keep is returned if the
       * section has it (as SCALARS or as a FIELD array).
       */
      std::vector<double>
      read_attributes(Words &words, const std::size_t n, const std::string &keep, std::string &next_keyword)
      {
        std::vector<double> kept;
        std::string         keyword;
        while (words.next(keyword))
          {
            if (keyword == "SCALARS")
              {
                const std::string name = words.word("the array's name");
                words.word("the array's type");
                // The component count is optional; LOOKUP_TABLE follows.
                std::string   token      = words.word("LOOKUP_TABLE");
                unsigned long components = 1;
                if (token != "LOOKUP_TABLE")
                  {
                    if (token.find_first_not_of("0123456789") != std::string::npos)
                      words.text.fail("SCALARS " + name + ": cannot read its number of components from '" +
                                      token + "'");
                    components = std::stoul(token);
                    token      = words.word("LOOKUP_TABLE");
                  }
                if (token != "LOOKUP_TABLE")
                  words.text.fail("SCALARS " + name + " needs a LOOKUP_TABLE line");
                words.word("the lookup table's name");
                auto values = words.numbers(n * components, "the values of '" + name + "'");
                if (name == keep && components == 1)
                  kept = std::move(values);
              }
            else if (keyword == "VECTORS" || keyword == "NORMALS" || keyword == "TENSORS")
              {
                words.word("the array's name");
                words.word("the array's type");
                words.numbers(n * (keyword == "TENSORS" ? 9 : 3), "the values of " + keyword);
              }
            else if (keyword == "FIELD")
              {
                words.word("the field's name");
                const auto arrays = static_cast<unsigned long>(words.number("the number of arrays"));
                for (unsigned long a = 0; a < arrays; ++a)
                  {
                    const std::string name       = words.word("an array's name");
                    const auto        components = static_cast<unsigned long>(words.number("its components"));
                    const auto        tuples     = static_cast<unsigned long>(words.number("its tuples"));
                    words.word("its type");
                    auto values = words.numbers(components * tuples, "the values of '" + name + "'");
                    if (name == keep && components == 1 && tuples == n)
                      kept = std::move(values);
                  }
              }
            else if (keyword == "METADATA")
              {
                if (words.word("INFORMATION") != "INFORMATION" || words.number("its count") != 0)
                  words.text.fail("METADATA with information is not read");
              }
            else
              {
                next_keyword = keyword;
                return kept;
              }
          }
        next_keyword.clear();
        return kept;
      }
    } // namespace


    ImportedMesh
    read_vtk_legacy(const std::string &file, const std::string &part_array)
    {
      MeshText    text(file);
      std::string version = text.require("the VTK header");
      if (version.rfind("# vtk DataFile Version", 0) != 0)
        text.fail("not a legacy VTK file (its first line must be '# vtk DataFile Version ...')");
      const bool v5 = version.find("5.") != std::string::npos;
      text.require("the title line");
      if (text.require("ASCII or BINARY").rfind("ASCII", 0) != 0)
        text.fail("binary legacy VTK files are not read: save the file as ASCII (or as .vtu)");
      if (text.require("the DATASET line").find("UNSTRUCTURED_GRID") == std::string::npos)
        text.fail("the dataset must be an UNSTRUCTURED_GRID");

      ImportedMesh mesh;
      mesh.file = file;
      Words               words(text);
      std::vector<double> connectivity, offsets, types, parts;
      std::string         keyword;
      words.next(keyword);
      while (!keyword.empty())
        {
          if (keyword == "POINTS")
            {
              const auto n = static_cast<std::size_t>(words.number("the number of points"));
              words.word("the points' type");
              const auto x = words.numbers(3 * n, "point coordinates");
              for (std::size_t i = 0; i < x.size(); i += 3)
                mesh.vertices.emplace_back(x[i], x[i + 1], x[i + 2]);
            }
          else if (keyword == "CELLS")
            {
              const auto n    = static_cast<std::size_t>(words.number("the number of cells"));
              const auto size = static_cast<std::size_t>(words.number("the size of the cell list"));
              if (v5)
                {
                  // OFFSETS (n + 1 of them, from 0) and CONNECTIVITY arrays.
                  if (words.word("OFFSETS") != "OFFSETS")
                    text.fail("a version 5 file needs OFFSETS after CELLS");
                  words.word("the offsets' type");
                  const auto all = words.numbers(n, "an offset");
                  offsets.assign(all.begin() + (n > 0), all.end());
                  if (words.word("CONNECTIVITY") != "CONNECTIVITY")
                    text.fail("a version 5 file needs CONNECTIVITY after OFFSETS");
                  words.word("the connectivity's type");
                  connectivity = words.numbers(size, "a point index");
                }
              else
                for (std::size_t c = 0; c < n; ++c)
                  {
                    const auto corners = static_cast<std::size_t>(words.number("a cell's number of points"));
                    for (const double v : words.numbers(corners, "a point index"))
                      connectivity.push_back(v);
                    offsets.push_back(connectivity.size());
                  }
            }
          else if (keyword == "CELL_TYPES")
            types = words.numbers(static_cast<std::size_t>(words.number("the number of cell types")), "a cell type");
          else if (keyword == "CELL_DATA" || keyword == "POINT_DATA")
            {
              const auto n    = static_cast<std::size_t>(words.number("the number of values"));
              auto       kept = read_attributes(words, n, keyword == "CELL_DATA" ? part_array : "", keyword);
              if (!kept.empty())
                parts = std::move(kept);
              continue;
            }
          else
            text.fail("unexpected keyword '" + keyword + "'");
          if (!words.next(keyword))
            keyword.clear();
        }
      VtkCells cells(mesh, part_array);
      cells.add(connectivity, offsets, types, parts, 0);
      cells.finish();
      return mesh;
    }
  } // namespace Geometry
} // namespace IceImpact
