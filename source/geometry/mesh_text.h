#pragma once

// Line-by-line reading of the text mesh formats (Gmsh, Abaqus) with the
// file and line in every message: what a user needs to find a bad line in
// a file of a million.

#include <ice_impact/geometry/imported_mesh.h>

#include <fstream>
#include <sstream>
#include <string>

namespace IceImpact
{
  namespace Geometry
  {
    class MeshText
    {
    public:
      explicit MeshText(const std::string &file)
        : file(file)
        , in(file)
      {
        if (!in)
          throw MeshFileError("cannot open mesh file '" + file + "'");
      }

      /** The next line; false at the end of the file. */
      bool
      next(std::string &line)
      {
        if (!std::getline(in, line))
          return false;
        ++number;
        if (!line.empty() && line.back() == '\r')
          line.pop_back();
        return true;
      }

      /** The next line, which must exist (@p what names what was expected). */
      std::string
      require(const std::string &what)
      {
        std::string line;
        if (!next(line))
          fail("the file ends where " + what + " was expected");
        return line;
      }

      [[noreturn]] void
      fail(const std::string &message) const
      {
        throw MeshFileError("mesh file '" + file + "', line " + std::to_string(number) + ": " + message);
      }

      /** Read @p n values of type T from @p line, or fail naming @p what. */
      template <typename T>
      void
      values(const std::string &line, T *out, const unsigned int n, const std::string &what) const
      {
        std::istringstream s(line);
        for (unsigned int i = 0; i < n; ++i)
          if (!(s >> out[i]))
            fail("cannot read " + what + " from '" + line + "'");
      }

      const std::string file;

    private:
      std::ifstream in;
      unsigned long number = 0;
    };
  } // namespace Geometry
} // namespace IceImpact
