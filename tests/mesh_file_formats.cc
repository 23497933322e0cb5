// Meshes from files (doc/running.md, "Meshes from files"): one block,
// 1.0 x 0.6 x 0.4 m in 5 x 3 x 2 hexahedra, written by this test in every
// format the 'mesh file' shape reads (Gmsh 2.2 and 4.1, Abaqus flat and
// with a part and *SOLID SECTION, VTU in ASCII and in base64 binary with
// both header encodings, legacy VTK 3.0 and 5.1). Two parts, x < 0.6 ("hull") and x > 0.6
// ("frame"); the bottom faces tagged "base", the top faces "deck".
// References:
//  - each part's volume and each tagged surface's area, exactly (analytic);
//  - the parts' names as the file gives them, in the documented order;
//  - a run on each imported mesh (base held, a pressure on the deck given
//    by the file's boundary id) against the same run on the generated
//    'block' shape (deck = its boundary id 5): energies within 1e-9, and
//    the two components' internal energies sum to the body's;
//  - files that must be refused (a tetrahedron, a boundary tag beyond
//    254, a cell without a physical volume, one inverted and one tangled
//    cell, an Abaqus C3D4, a cell in two sections, a VTU wedge, compressed
//    VTU, an unknown extension) are refused with a message that names the
//    file and what is wrong; a mesh numbered the other way round
//    throughout is accepted with its volume.
// Run on 1 and 2 ranks.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/geometry/imported_mesh.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>

#include "tests.h"
#include "time_history.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr unsigned int nx = 5, ny = 3, nz = 2;
  constexpr double       h  = 0.2;

  unsigned int
  node(const unsigned int i, const unsigned int j, const unsigned int k)
  {
    return i + (nx + 1) * (j + (ny + 1) * k);
  }

  /** The file's number of node n: sparse, as exported meshes are. */
  unsigned long
  tag(const unsigned int n)
  {
    return 1000 + 3 * n;
  }

  struct Hex
  {
    std::array<unsigned int, 8> corners; // VTK/Gmsh/Abaqus order
    bool                        hull;
    unsigned int                k;
  };

  /** The cells, corners counter-clockwise at the bottom, then the top. */
  std::vector<Hex>
  hexahedra()
  {
    std::vector<Hex> cells;
    for (unsigned int k = 0; k < nz; ++k)
      for (unsigned int j = 0; j < ny; ++j)
        for (unsigned int i = 0; i < nx; ++i)
          cells.push_back({{node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                            node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                            node(i, j + 1, k + 1)},
                           i < 3,
                           k});
    return cells;
  }

  /** Bottom (k = 0) or top (k = nz) quadrilaterals, counter-clockwise. */
  std::vector<std::array<unsigned int, 4>>
  quadrilaterals(const unsigned int k)
  {
    std::vector<std::array<unsigned int, 4>> quads;
    for (unsigned int j = 0; j < ny; ++j)
      for (unsigned int i = 0; i < nx; ++i)
        quads.push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k)});
    return quads;
  }

  dealii::Point<3>
  position(const unsigned int n)
  {
    return {h * (n % (nx + 1)), h * ((n / (nx + 1)) % (ny + 1)), h * (n / ((nx + 1) * (ny + 1)))};
  }

  constexpr unsigned int n_nodes = (nx + 1) * (ny + 1) * (nz + 1);

  /** Options of the Gmsh writer that make the bad files. */
  struct GmshVariant
  {
    bool         v4            = false;
    int          deck_tag      = 9;
    bool         tetrahedron   = false; // one extra cell of type 4
    bool         untagged_cell = false; // cell 3 without a physical tag
    int          inverted_cell = -1;    // top and bottom swapped
    int          tangled_cell  = -1;    // two corners swapped
    bool         all_mirrored  = false;
  };

  std::array<unsigned int, 8>
  written_corners(const Hex &cell, const unsigned int c, const GmshVariant &v)
  {
    auto corners = cell.corners;
    if (v.all_mirrored || int(c) == v.inverted_cell)
      for (unsigned int i = 0; i < 4; ++i)
        std::swap(corners[i], corners[i + 4]);
    if (int(c) == v.tangled_cell)
      std::swap(corners[0], corners[1]);
    return corners;
  }

  void
  write_gmsh(const std::string &file, const GmshVariant &v = {})
  {
    std::ofstream out(file);
    out.precision(17);
    const auto cells = hexahedra();
    const auto base = quadrilaterals(0), deck = quadrilaterals(nz);
    out << "$MeshFormat\n" << (v.v4 ? "4.1" : "2.2") << " 0 8\n$EndMeshFormat\n";
    out << "$PhysicalNames\n4\n2 7 \"base\"\n2 " << v.deck_tag << " \"deck\"\n3 11 \"hull\"\n3 12 \"frame\"\n"
        << "$EndPhysicalNames\n";
    if (!v.v4)
      {
        out << "$Nodes\n" << n_nodes << '\n';
        for (unsigned int n = 0; n < n_nodes; ++n)
          out << tag(n) << ' ' << position(n) << '\n';
        out << "$EndNodes\n$Elements\n" << cells.size() + base.size() + deck.size() + v.tetrahedron << '\n';
        unsigned long number = 1;
        for (unsigned int c = 0; c < cells.size(); ++c)
          {
            if (v.untagged_cell && c == 3)
              out << number++ << " 5 0";
            else
              out << number++ << " 5 2 " << (cells[c].hull ? 11 : 12) << ' ' << (cells[c].hull ? 1 : 2);
            for (const unsigned int n : written_corners(cells[c], c, v))
              out << ' ' << tag(n);
            out << '\n';
          }
        if (v.tetrahedron)
          out << number++ << " 4 2 12 2 " << tag(0) << ' ' << tag(1) << ' ' << tag(6) << ' ' << tag(24) << '\n';
        for (const auto &[quads, physical] : {std::pair{base, 7}, std::pair{deck, v.deck_tag}})
          for (const auto &q : quads)
            out << number++ << " 3 2 " << physical << " 3 " << tag(q[0]) << ' ' << tag(q[1]) << ' '
                << tag(q[2]) << ' ' << tag(q[3]) << '\n';
        out << "$EndElements\n";
        return;
      }
    // Format 4.1: entities (two volumes, two surfaces) carry the physical
    // tags; all nodes in one block of the first volume.
    out << "$Entities\n0 0 2 2\n"
        << "1 0 0 0 1 0.6 0 1 7 0\n2 0 0 0.4 1 0.6 0.4 1 " << v.deck_tag << " 0\n"
        << "1 0 0 0 0.6 0.6 0.4 1 11 0\n2 0.6 0 0 1 0.6 0.4 1 12 0\n$EndEntities\n";
    out << "$Nodes\n1 " << n_nodes << ' ' << tag(0) << ' ' << tag(n_nodes - 1) << "\n3 1 0 " << n_nodes << '\n';
    for (unsigned int n = 0; n < n_nodes; ++n)
      out << tag(n) << '\n';
    for (unsigned int n = 0; n < n_nodes; ++n)
      out << position(n) << '\n';
    out << "$EndNodes\n$Elements\n4 " << cells.size() + base.size() + deck.size() << " 1 "
        << cells.size() + base.size() + deck.size() << '\n';
    unsigned long number = 1;
    for (const bool hull : {true, false})
      {
        out << "3 " << (hull ? 1 : 2) << " 5 " << (hull ? 18 : 12) << '\n';
        for (unsigned int c = 0; c < cells.size(); ++c)
          if (cells[c].hull == hull)
            {
              out << number++;
              for (const unsigned int n : written_corners(cells[c], c, v))
                out << ' ' << tag(n);
              out << '\n';
            }
      }
    for (const auto &[quads, entity] : {std::pair{base, 1}, std::pair{deck, 2}})
      {
        out << "2 " << entity << " 3 " << quads.size() << '\n';
        for (const auto &q : quads)
          out << number++ << ' ' << tag(q[0]) << ' ' << tag(q[1]) << ' ' << tag(q[2]) << ' ' << tag(q[3]) << '\n';
      }
    out << "$EndElements\n";
  }

  /**
   * Abaqus: flat (element sets on the *ELEMENT lines) or as Abaqus/CAE
   * writes it (a part, sets by GENERATE, *SOLID SECTION, an instance).
   */
  void
  write_abaqus(const std::string &file, const bool cae, const std::string &type = "C3D8R",
               const bool overlapping_sections = false)
  {
    std::ofstream out(file);
    out.precision(17);
    const auto cells = hexahedra();
    out << "** written by mesh_file_formats\n*Heading\n";
    if (cae)
      out << "*Part, name=Block\n";
    out << "*Node\n";
    for (unsigned int n = 0; n < n_nodes; ++n)
      {
        const auto x = position(n);
        out << tag(n) << ", " << x[0] << ", " << x[1] << ", " << x[2] << '\n';
      }
    const auto element_lines = [&](const bool hull) {
      for (unsigned int c = 0; c < cells.size(); ++c)
        if (cells[c].hull == hull)
          {
            // Continued on a second line, as long element lines are.
            out << 1 + c;
            for (unsigned int i = 0; i < 8; ++i)
              out << ", " << (i == 5 ? "\n" : "") << tag(cells[c].corners[i]);
            out << '\n';
          }
    };
    if (!cae)
      {
        out << "*Element, type=" << type << ", elset=Hull\n";
        element_lines(true);
        out << "*ELEMENT, TYPE=" << type << ", ELSET=Frame\n";
        element_lines(false);
      }
    else
      {
        out << "*Element, type=" << type << '\n';
        element_lines(true);
        element_lines(false);
        out << "*Elset, elset=Hull\n";
        for (unsigned int c = 0; c < cells.size(); ++c)
          if (cells[c].hull)
            out << 1 + c << (c + 1 < cells.size() ? ",\n" : "\n");
        out << "*Elset, elset=Frame\n";
        for (unsigned int c = 0; c < cells.size(); ++c)
          if (!cells[c].hull)
            out << 1 + c << ", ";
        out << '\n';
        out << "*Solid Section, elset=Hull, material=Steel\n,\n";
        out << "*Solid Section, elset=Frame, material=Steel\n,\n";
        out << "*End Part\n*Assembly, name=Assembly\n*Instance, name=Block-1, part=Block\n*End Instance\n";
      }
    if (overlapping_sections)
      out << "*Elset, elset=Everything, generate\n1, 30\n*Solid Section, elset=Everything, material=Steel\n";
    out << "*Elset, elset=bottom_cells, generate\n1, 15, 1\n";
    out << "*Elset, elset=top_cells, generate\n16, 30, 1\n";
    out << "*Surface, type=ELEMENT, name=base\nbottom_cells, S1\n";
    out << "*Surface, name=deck\ntop_cells, S2\n";
    if (cae)
      out << "*End Assembly\n";
  }

  std::string
  base64(const std::vector<unsigned char> &bytes)
  {
    static const char *digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string        text;
    for (std::size_t i = 0; i < bytes.size(); i += 3)
      {
        const unsigned int n = bytes.size() - i;
        const unsigned int v = bytes[i] << 16 | (n > 1 ? bytes[i + 1] << 8 : 0) | (n > 2 ? bytes[i + 2] : 0);
        text += digits[v >> 18 & 63];
        text += digits[v >> 12 & 63];
        text += n > 1 ? digits[v >> 6 & 63] : '=';
        text += n > 2 ? digits[v & 63] : '=';
      }
    return text;
  }

  /** VTU encodings of a DataArray's values. */
  enum class Encoding
  {
    ascii,
    binary_separate_uint64, // base64(count) base64(values), 8-byte count
    binary_joint_uint32     // base64(count + values), 4-byte count
  };

  template <typename T>
  std::string
  data_array(const std::string &type, const std::string &name, const unsigned int components,
             const std::vector<T> &values, const Encoding encoding)
  {
    std::ostringstream out;
    out.precision(17);
    out << "<DataArray type=\"" << type << "\"" << (name.empty() ? "" : " Name=\"" + name + "\"")
        << (components > 1 ? " NumberOfComponents=\"" + std::to_string(components) + "\"" : "")
        << " format=\"" << (encoding == Encoding::ascii ? "ascii" : "binary") << "\">\n";
    if (encoding == Encoding::ascii)
      for (const T v : values)
        out << +v << ' ';
    else
      {
        std::vector<unsigned char> data(values.size() * sizeof(T));
        std::memcpy(data.data(), values.data(), data.size());
        if (encoding == Encoding::binary_separate_uint64)
          {
            const std::uint64_t        count = data.size();
            std::vector<unsigned char> header(8);
            std::memcpy(header.data(), &count, 8);
            out << base64(header) << base64(data);
          }
        else
          {
            const std::uint32_t        count = data.size();
            std::vector<unsigned char> joint(4);
            std::memcpy(joint.data(), &count, 4);
            joint.insert(joint.end(), data.begin(), data.end());
            out << base64(joint);
          }
      }
    out << "\n</DataArray>\n";
    return out.str();
  }

  void
  write_vtu(const std::string &file, const Encoding encoding, const bool wedge = false,
            const bool compressed = false)
  {
    const auto           cells = hexahedra();
    const auto           base = quadrilaterals(0), deck = quadrilaterals(nz);
    std::vector<double>  points;
    std::vector<int64_t> connectivity, offsets;
    std::vector<uint8_t> types;
    std::vector<int32_t> material;
    for (unsigned int n = 0; n < n_nodes; ++n)
      for (unsigned int d = 0; d < 3; ++d)
        points.push_back(position(n)[d]);
    for (const Hex &cell : cells)
      {
        connectivity.insert(connectivity.end(), cell.corners.begin(), cell.corners.end());
        offsets.push_back(connectivity.size());
        types.push_back(12);
        material.push_back(cell.hull ? 3 : 5);
      }
    for (const auto &[quads, id] : {std::pair{base, 7}, std::pair{deck, 9}})
      for (const auto &q : quads)
        {
          connectivity.insert(connectivity.end(), q.begin(), q.end());
          offsets.push_back(connectivity.size());
          types.push_back(9);
          material.push_back(id);
        }
    if (wedge)
      {
        connectivity.insert(connectivity.end(), {0, 1, 6, 24, 25, 30});
        offsets.push_back(connectivity.size());
        types.push_back(13);
        material.push_back(5);
      }
    std::ofstream out(file);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
           "byte_order=\"LittleEndian\" header_type=\""
        << (encoding == Encoding::binary_joint_uint32 ? "UInt32" : "UInt64") << "\""
        << (compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n<UnstructuredGrid>\n"
        << "<Piece NumberOfPoints=\"" << n_nodes << "\" NumberOfCells=\"" << types.size() << "\">\n"
        << "<Points>\n" << data_array("Float64", "", 3, points, encoding) << "</Points>\n<Cells>\n"
        << data_array("Int64", "connectivity", 1, connectivity, encoding)
        << data_array("Int64", "offsets", 1, offsets, encoding) << data_array("UInt8", "types", 1, types, encoding)
        << "</Cells>\n<CellData>\n" << data_array("Int32", "MaterialID", 1, material, encoding)
        << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  }

  /** Legacy VTK: version 3.0 with a SCALARS array, or 5.1 with a FIELD array. */
  void
  write_vtk_legacy(const std::string &file, const bool v5)
  {
    const auto    cells = hexahedra();
    const auto    base = quadrilaterals(0), deck = quadrilaterals(nz);
    std::ofstream out(file);
    out.precision(17);
    out << "# vtk DataFile Version " << (v5 ? "5.1" : "3.0") << "\nblock\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    out << "POINTS " << n_nodes << " double\n";
    for (unsigned int n = 0; n < n_nodes; ++n)
      out << position(n) << '\n';
    std::vector<std::vector<unsigned int>> all;
    std::vector<int>                       types, material;
    for (const Hex &cell : cells)
      {
        all.emplace_back(cell.corners.begin(), cell.corners.end());
        types.push_back(12);
        material.push_back(cell.hull ? 3 : 5);
      }
    for (const auto &[quads, id] : {std::pair{base, 7}, std::pair{deck, 9}})
      for (const auto &q : quads)
        {
          all.emplace_back(q.begin(), q.end());
          types.push_back(9);
          material.push_back(id);
        }
    std::size_t size = 0;
    for (const auto &c : all)
      size += c.size();
    if (v5)
      {
        out << "CELLS " << all.size() + 1 << ' ' << size << "\nOFFSETS vtktypeint64\n0";
        std::size_t offset = 0;
        for (const auto &c : all)
          out << ' ' << (offset += c.size());
        out << "\nCONNECTIVITY vtktypeint64\n";
        for (const auto &c : all)
          for (const unsigned int v : c)
            out << v << ' ';
        out << '\n';
      }
    else
      {
        out << "CELLS " << all.size() << ' ' << size + all.size() << '\n';
        for (const auto &c : all)
          {
            out << c.size();
            for (const unsigned int v : c)
              out << ' ' << v;
            out << '\n';
          }
      }
    out << "CELL_TYPES " << types.size() << '\n';
    for (const int t : types)
      out << t << '\n';
    out << "CELL_DATA " << types.size() << '\n';
    // An array that is not the part array comes first, to be skipped.
    out << "SCALARS quality double\nLOOKUP_TABLE default\n";
    for (std::size_t c = 0; c < types.size(); ++c)
      out << "0.5\n";
    if (v5)
      out << "FIELD FieldData 1\nMaterialID 1 " << types.size() << " int\n";
    else
      out << "SCALARS MaterialID int 1\nLOOKUP_TABLE default\n";
    for (const int m : material)
      out << m << ' ';
    out << "\nPOINT_DATA " << n_nodes << "\nVECTORS velocity double\n";
    for (unsigned int n = 0; n < n_nodes; ++n)
      out << "0 0 1\n";
  }

  /** Volume per material id and area per boundary id of a triangulation. */
  std::pair<std::map<unsigned int, double>, std::map<unsigned int, double>>
  measures(const dealii::Triangulation<3> &tria)
  {
    std::map<unsigned int, double> volume, area;
    for (const auto &cell : tria.active_cell_iterators())
      {
        volume[cell->material_id()] += cell->measure();
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            area[cell->face(f)->boundary_id()] += cell->face(f)->measure();
      }
    return {volume, area};
  }

  /** The run of doc/running.md's block under a deck pressure; its last row. */
  testing::TimeHistory
  run(const std::string &shape, const std::string &deck_id, const std::string &directory)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm, {"block"});
    prm.parse_input_from_string(R"(
      set Mode = collision
      subsection Bodies
        set Names = block
        subsection block
          set Material model = linear elastic
          subsection Material models
            subsection linear elastic
              set Young's modulus = 2e9
              set Poisson's ratio = 0.3
              set Density = 900
            end
          end
          )" + shape + R"(
          subsection Boundary conditions
            set Fixed nodes = plane z 0
            set Pressure boundaries = )" + deck_id + R"(
            set Pressure = 1e6 * min(t / 2e-3, 1)
          end
        end
      end
      subsection Contact
        set Interfaces = none
      end
      subsection Time
        set End time = 4e-3
      end
      subsection Output
        set Directory = )" + directory + R"(
        set Overwrite existing output = true
        set Plots = false
        set Time history interval = 1000000
      end
    )");
    Collision::Run collision;
    collision.parse_parameters(prm);
    std::ostringstream log;
    collision.execute(log, MPI_COMM_WORLD);
    MPI_Barrier(MPI_COMM_WORLD);
    return testing::TimeHistory(directory + "/time_history.csv");
  }

  /** The message of the error that reading and meshing @p read raises; "" if none. */
  std::string
  refusal(const std::function<Geometry::ImportedMesh()> &read)
  {
    try
      {
        dealii::Triangulation<3> tria;
        read().create_triangulation(tria);
      }
    catch (const Geometry::MeshFileError &error)
      {
        return error.what();
      }
    return "";
  }

  bool
  contains(const std::string &text, const std::vector<std::string> &words)
  {
    for (const std::string &word : words)
      if (text.find(word) == std::string::npos)
        return false;
    return !text.empty();
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  // Each rank writes its own copies, so that no rank reads a file another
  // is still writing.
  const std::string dir = "files." + std::to_string(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  std::filesystem::create_directories(dir);

  struct Format
  {
    std::string                                   name, file, deck_id;
    std::vector<std::string>                      parts;
    std::map<unsigned int, double>                areas; // boundary id -> m²
    std::function<void(const std::string &)>      write;
  };
  const std::map<unsigned int, double> gmsh_areas = {{0, 1.28}, {7, 0.6}, {9, 0.6}},
                                       abaqus_areas = {{0, 1.28}, {1, 0.6}, {2, 0.6}};
  const std::vector<Format> formats = {
    {"Gmsh 2.2", "block22.msh", "9", {"hull", "frame"}, gmsh_areas, [](auto f) { write_gmsh(f); }},
    {"Gmsh 4.1", "block41.msh", "9", {"hull", "frame"}, gmsh_areas,
     [](auto f) { write_gmsh(f, GmshVariant{true}); }},
    {"Abaqus flat", "flat.inp", "2", {"Hull", "Frame"}, abaqus_areas, [](auto f) { write_abaqus(f, false); }},
    {"Abaqus/CAE part", "cae.inp", "2", {"Hull", "Frame"}, abaqus_areas, [](auto f) { write_abaqus(f, true); }},
    {"VTU ascii", "ascii.vtu", "9", {"MaterialID 3", "MaterialID 5"}, gmsh_areas,
     [](auto f) { write_vtu(f, Encoding::ascii); }},
    {"VTU binary, 8-byte header apart", "separate.vtu", "9", {"MaterialID 3", "MaterialID 5"}, gmsh_areas,
     [](auto f) { write_vtu(f, Encoding::binary_separate_uint64); }},
    {"VTU binary, 4-byte header joint", "joint.vtu", "9", {"MaterialID 3", "MaterialID 5"}, gmsh_areas,
     [](auto f) { write_vtu(f, Encoding::binary_joint_uint32); }},
    {"legacy VTK 3.0", "v3.vtk", "9", {"MaterialID 3", "MaterialID 5"}, gmsh_areas,
     [](auto f) { write_vtk_legacy(f, false); }},
    {"legacy VTK 5.1", "v5.vtk", "9", {"MaterialID 3", "MaterialID 5"}, gmsh_areas,
     [](auto f) { write_vtk_legacy(f, true); }}};

  const auto read = [](const std::string &file) {
    const std::string extension = std::filesystem::path(file).extension().string();
    return extension == ".msh" ? Geometry::read_gmsh(file) :
           extension == ".inp" ? Geometry::read_abaqus(file) :
           extension == ".vtu" ? Geometry::read_vtu(file, "MaterialID") :
                                 Geometry::read_vtk_legacy(file, "MaterialID");
  };

  const auto reference = run("set Shape = block\n subsection Shapes\n subsection block\n set Size = 1, 0.6, 0.4\n"
                             " set Element size = 0.2\n end\n end",
                             "5", "generated_block");
  const auto &ref = reference.rows.back();
  for (const Format &format : formats)
    {
      const std::string file = dir + "/" + format.file;
      format.write(file);
      std::string failure;
      try
        {
          const auto               mesh = read(file);
          dealii::Triangulation<3> tria;
          mesh.create_triangulation(tria);
          const auto [volume, area] = measures(tria);
          bool ok = tria.n_active_cells() == 30 && mesh.part_names == format.parts &&
                    std::abs(volume.at(0) - 0.144) < 1e-14 && std::abs(volume.at(1) - 0.096) < 1e-14;
          for (const auto &[id, a] : format.areas)
            ok = ok && area.count(id) && std::abs(area.at(id) - a) < 1e-13;
          ok = ok && area.size() == format.areas.size();
          if (root)
            check(ok, format.name + ": 30 hexahedra, components '" + mesh.part_names[0] + "' " +
                        fmt(volume.at(0), 6) + " m³ and '" + mesh.part_names[1] + "' " + fmt(volume.at(1), 6) +
                        " m³, deck and base 0.6 m² each under their ids");
        }
      catch (const std::exception &error)
        {
          failure = error.what();
        }
      if (root && !failure.empty())
        check(false, format.name + ": " + failure);

      std::unique_ptr<testing::TimeHistory> imported;
      try
        {
          imported = std::make_unique<testing::TimeHistory>(
            run("set Shape = mesh file\n subsection Shapes\n subsection mesh file\n set File = " + file +
                  "\n end\n end",
                format.deck_id, "imported_" + std::to_string(&format - formats.data())));
        }
      catch (const std::exception &error)
        {
          if (root)
            check(false, format.name + ": the run stopped: " + error.what());
          continue;
        }
      if (!root)
        continue;
      const auto &history = *imported;
      const auto  &last  = history.rows.back();
      const double error = std::max({std::abs(history(last, "elastic") / history(ref, "elastic") - 1),
                                     std::abs(history(last, "kinetic") / history(ref, "kinetic") - 1),
                                     std::abs(history(last, "external_work") / history(ref, "external_work") - 1)});
      const std::string hull = "internal:block/" + format.parts[0], frame = "internal:block/" + format.parts[1];
      std::string hull_column = hull, frame_column = frame;
      for (std::string *column : {&hull_column, &frame_column})
        for (char &c : *column)
          if (c == ' ')
            c = '_';
      const bool   columns = history.has(hull_column) && history.has(frame_column);
      const double parts   = columns ? history(last, hull_column) + history(last, frame_column) : 0;
      check(error < 1e-9 && columns &&
              testing::relatively_close(parts, history(last, "elastic"), 1e-12) &&
              history(last, hull_column) > 0 && history(last, frame_column) > 0,
            format.name + ": the run matches the generated block's (elastic, kinetic, pressure work within " +
              "1e-9: " + fmt(error, 1) + "), and the two components' energies sum to the body's");
    }

  // Refused files: the message names the file and the fault.
  const std::vector<std::tuple<std::string, std::function<Geometry::ImportedMesh()>, std::vector<std::string>>>
    refused = {
      {"a tetrahedron",
       [&] { write_gmsh(dir + "/tet.msh", [] { GmshVariant v; v.tetrahedron = true; return v; }());
             return Geometry::read_gmsh(dir + "/tet.msh"); },
       {"tet.msh", "4-node tetrahedron"}},
      {"a boundary tag beyond 254",
       [&] { write_gmsh(dir + "/tag.msh", [] { GmshVariant v; v.deck_tag = 300; return v; }());
             return Geometry::read_gmsh(dir + "/tag.msh"); },
       {"tag.msh", "300", "0-254"}},
      {"a cell without a physical volume",
       [&] { write_gmsh(dir + "/untagged.msh", [] { GmshVariant v; v.untagged_cell = true; return v; }());
             return Geometry::read_gmsh(dir + "/untagged.msh"); },
       {"untagged.msh", "hexahedron 4", "no physical volume"}},
      {"one inverted cell",
       [&] { write_gmsh(dir + "/inverted.msh", [] { GmshVariant v; v.inverted_cell = 4; return v; }());
             return Geometry::read_gmsh(dir + "/inverted.msh"); },
       {"inverted.msh", "1 of 30", "inverted", "cell 5"}},
      {"a tangled cell",
       [&] { write_gmsh(dir + "/tangled.msh", [] { GmshVariant v; v.tangled_cell = 7; return v; }());
             return Geometry::read_gmsh(dir + "/tangled.msh"); },
       {"tangled.msh", "cell 8", "tangled"}},
      {"an Abaqus C3D4",
       [&] { write_abaqus(dir + "/tet.inp", false, "C3D4"); return Geometry::read_abaqus(dir + "/tet.inp"); },
       {"tet.inp", "C3D4", "not a hexahedron"}},
      {"an element in two sections",
       [&] { write_abaqus(dir + "/two.inp", true, "C3D8R", true); return Geometry::read_abaqus(dir + "/two.inp"); },
       {"two.inp", "element 1", "'Hull' and 'Everything'"}},
      {"a VTU wedge",
       [&] { write_vtu(dir + "/wedge.vtu", Encoding::ascii, true); return Geometry::read_vtu(dir + "/wedge.vtu", "MaterialID"); },
       {"wedge.vtu", "wedge", "VTK type 13"}},
      {"compressed VTU",
       [&] { write_vtu(dir + "/zlib.vtu", Encoding::ascii, false, true); return Geometry::read_vtu(dir + "/zlib.vtu", "MaterialID"); },
       {"zlib.vtu", "compressed"}}};
  for (const auto &[what, reader, words] : refused)
    {
      const std::string message = refusal(reader);
      if (root)
        check(contains(message, words), "refused, " + what + ": " + message);
    }

  {
    write_gmsh(dir + "/mirrored.msh", [] { GmshVariant v; v.all_mirrored = true; return v; }());
    dealii::Triangulation<3> tria;
    Geometry::read_gmsh(dir + "/mirrored.msh").create_triangulation(tria);
    const auto [volume, area] = measures(tria);
    if (root)
      check(std::abs(volume.at(0) + volume.at(1) - 0.24) < 1e-14 && std::abs(area.at(9) - 0.6) < 1e-13,
            "a mesh numbered the other way round throughout: accepted, volume " +
              fmt(volume.at(0) + volume.at(1), 6) + " m³, deck 0.6 m²");
  }

  // Through the shape: an unknown extension names 'Format'.
  {
    std::ofstream(dir + "/block.stl") << "solid\n";
    dealii::ParameterHandler prm;
    declare_parameters(prm, {"block"});
    prm.parse_input_from_string("set Mode = collision\nsubsection Bodies\nset Names = block\nsubsection block\n"
                                "set Shape = mesh file\nsubsection Shapes\nsubsection mesh file\nset File = " +
                                dir + "/block.stl\nend\nend\nend\nend\n");
    std::string entry;
    try
      {
        Collision::Run collision;
        collision.parse_parameters(prm);
      }
    catch (const InputError &error)
      {
        entry = error.entry_path() + ": " + error.reason();
      }
    if (root)
      check(contains(entry, {"Bodies/block/Shapes/mesh file/Format", "block.stl"}),
            "unknown extension: " + entry);
  }

  MPI_Barrier(MPI_COMM_WORLD);
  if (testing::failures() == 0)
    {
      std::filesystem::remove_all(dir);
      if (root)
        {
          std::filesystem::remove_all("generated_block");
          for (std::size_t k = 0; k < formats.size(); ++k)
            std::filesystem::remove_all("imported_" + std::to_string(k));
        }
    }
  return testing::finish();
}
