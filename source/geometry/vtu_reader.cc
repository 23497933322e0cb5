#include <deal.II/base/utilities.h>

#include <ice_impact/geometry/imported_mesh.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "vtk_cells.h"

#include <cstring>
#include <map>
#include <sstream>

namespace IceImpact
{
  namespace Geometry
  {
    namespace
    {
      using boost::property_tree::ptree;

      [[noreturn]] void
      fail(const std::string &file, const std::string &message)
      {
        throw MeshFileError("mesh file '" + file + "': " + message);
      }

      template <typename T>
      void
      append(const std::vector<unsigned char> &bytes, const std::size_t begin, const std::size_t n,
             std::vector<double> &out)
      {
        for (std::size_t i = 0; i < n; ++i)
          {
            T value;
            std::memcpy(&value, bytes.data() + begin + i * sizeof(T), sizeof(T));
            out.push_back(static_cast<double>(value));
          }
      }

      /**
       * The values of a DataArray, ASCII or inline binary. Binary data are
       * base64 of a byte count (UInt32 or UInt64, the file's header_type)
       * followed by the values; writers encode the count and the values
       * either together or as two base64 strings, which the padding of the
       * first one tells apart.
       */
      std::vector<double>
      read_array(const ptree &array, const std::string &file, const std::string &header_type)
      {
        const std::string type   = array.get<std::string>("<xmlattr>.type", "");
        const std::string format = array.get<std::string>("<xmlattr>.format", "ascii");
        const std::string name   = array.get<std::string>("<xmlattr>.Name", "Points");
        std::vector<double> values;
        if (format == "ascii")
          {
            std::istringstream s(array.data());
            double             v;
            while (s >> v)
              values.push_back(v);
            if (!s.eof())
              fail(file, "cannot read the ASCII values of the array '" + name + "'");
            return values;
          }
        if (format != "binary")
          fail(file, "the array '" + name + "' is stored as '" + format +
                       "': only ASCII and inline binary data are read (ParaView: save with data mode "
                       "'Ascii' or 'Binary' and no compression)");
        std::string text;
        for (const char c : array.data())
          if (!std::isspace(static_cast<unsigned char>(c)))
            text += c;
        const std::size_t header_bytes = header_type == "UInt64" ? 8 : 4;
        const std::size_t header_chars = 4 * ((header_bytes + 2) / 3);
        std::vector<unsigned char> bytes;
        std::size_t                begin;
        if (text.size() >= header_chars && text[header_chars - 1] == '=')
          {
            bytes = dealii::Utilities::decode_base64(text.substr(header_chars));
            begin = 0;
          }
        else
          {
            bytes = dealii::Utilities::decode_base64(text);
            begin = header_bytes;
          }
        const std::map<std::string, std::size_t> sizes = {{"Float32", 4}, {"Float64", 8}, {"Int8", 1},
                                                          {"UInt8", 1},   {"Int16", 2},   {"UInt16", 2},
                                                          {"Int32", 4},   {"UInt32", 4},  {"Int64", 8},
                                                          {"UInt64", 8}};
        const auto size = sizes.find(type);
        if (size == sizes.end())
          fail(file, "the array '" + name + "' has the unknown type '" + type + "'");
        if (bytes.size() < begin)
          fail(file, "the binary array '" + name + "' is shorter than its header");
        const std::size_t n = (bytes.size() - begin) / size->second;
        if (type == "Float32")
          append<float>(bytes, begin, n, values);
        else if (type == "Float64")
          append<double>(bytes, begin, n, values);
        else if (type == "Int8")
          append<std::int8_t>(bytes, begin, n, values);
        else if (type == "UInt8")
          append<std::uint8_t>(bytes, begin, n, values);
        else if (type == "Int16")
          append<std::int16_t>(bytes, begin, n, values);
        else if (type == "UInt16")
          append<std::uint16_t>(bytes, begin, n, values);
        else if (type == "Int32")
          append<std::int32_t>(bytes, begin, n, values);
        else if (type == "UInt32")
          append<std::uint32_t>(bytes, begin, n, values);
        else if (type == "Int64")
          append<std::int64_t>(bytes, begin, n, values);
        else
          append<std::uint64_t>(bytes, begin, n, values);
        return values;
      }

      /** The DataArray named @p name among the children of @p parent, or null. */
      const ptree *
      find_array(const ptree &parent, const std::string &name)
      {
        for (const auto &child : parent)
          if (child.first == "DataArray" && child.second.get<std::string>("<xmlattr>.Name", "") == name)
            return &child.second;
        return nullptr;
      }
    } // namespace


    ImportedMesh
    read_vtu(const std::string &file, const std::string &part_array)
    {
      ptree tree;
      try
        {
          boost::property_tree::read_xml(file, tree);
        }
      catch (const boost::property_tree::xml_parser_error &error)
        {
          fail(file, std::string("not readable XML: ") + error.what());
        }
      const ptree *root = nullptr;
      if (const auto vtk = tree.get_child_optional("VTKFile"))
        root = &*vtk;
      if (!root || root->get<std::string>("<xmlattr>.type", "") != "UnstructuredGrid")
        fail(file, "not a VTK unstructured grid (<VTKFile type=\"UnstructuredGrid\">)");
      if (root->get<std::string>("<xmlattr>.byte_order", "LittleEndian") != "LittleEndian")
        fail(file, "big-endian binary data are not read");
      if (root->get_optional<std::string>("<xmlattr>.compressor"))
        fail(file, "compressed data are not read: save without compression");
      if (root->get_child_optional("AppendedData"))
        fail(file, "appended data are not read: save with the data inline (ParaView: 'Binary' or 'Ascii' data mode)");
      const std::string header_type = root->get<std::string>("<xmlattr>.header_type", "UInt32");

      ImportedMesh mesh;
      mesh.file = file;
      VtkCells cells(mesh, part_array);
      for (const auto &piece : root->get_child("UnstructuredGrid"))
        {
          if (piece.first != "Piece")
            continue;
          const unsigned int first_vertex = mesh.vertices.size();
          const ptree *points = nullptr;
          if (const auto p = piece.second.get_child_optional("Points"))
            for (const auto &child : *p)
              if (child.first == "DataArray")
                points = &child.second;
          const auto cells_node = piece.second.get_child_optional("Cells");
          if (!points || !cells_node)
            fail(file, "a <Piece> needs <Points> and <Cells>");
          const auto x = read_array(*points, file, header_type);
          if (x.size() % 3 != 0)
            fail(file, "the points' array does not hold three coordinates per point");
          for (std::size_t i = 0; i < x.size(); i += 3)
            mesh.vertices.emplace_back(x[i], x[i + 1], x[i + 2]);

          const ptree *c = find_array(*cells_node, "connectivity"), *o = find_array(*cells_node, "offsets"),
                      *t = find_array(*cells_node, "types");
          if (!c || !o || !t)
            fail(file, "<Cells> needs the arrays 'connectivity', 'offsets' and 'types'");
          std::vector<double> part_values;
          if (const auto data = piece.second.get_child_optional("CellData"))
            if (const ptree *a = find_array(*data, part_array))
              part_values = read_array(*a, file, header_type);
          cells.add(read_array(*c, file, header_type), read_array(*o, file, header_type),
                    read_array(*t, file, header_type), part_values, first_vertex);
        }
      cells.finish();
      return mesh;
    }
  } // namespace Geometry
} // namespace IceImpact
