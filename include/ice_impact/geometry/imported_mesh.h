#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * A mesh file that cannot be used: malformed, of an unsupported cell
     * type or format, or with inverted cells. The message names the file
     * (and the line where one is known); the shape that reads it adds the
     * parameter entry that named the file.
     */
    class MeshFileError : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /**
     * A hexahedral mesh as a file holds it, before it becomes a
     * triangulation: the vertices, the cells with the part (component) each
     * belongs to, the named boundary faces. The readers (Gmsh, Abaqus, VTU)
     * fill it in the same way, so that the checks and the triangulation are
     * made once for every format (doc/running.md, "Meshes from files").
     */
    struct ImportedMesh
    {
      /** The file it came from, for messages. */
      std::string file;

      std::vector<dealii::Point<3>> vertices;

      struct Cell
      {
        /** Vertex indices in deal.II's (lexicographic) order. */
        std::array<unsigned int, 8> vertices;
        /** Index into part_names. */
        unsigned int part = 0;
        /** The cell's number in the file, for messages. */
        unsigned long file_number = 0;
      };
      std::vector<Cell> cells;

      /** Names of the parts: physical volumes, element sets, cell-data values. */
      std::vector<std::string> part_names{"all"};

      struct BoundaryFace
      {
        std::array<unsigned int, 4> vertices;
        dealii::types::boundary_id  id = 0;
      };
      std::vector<BoundaryFace> boundary_faces;

      /** Names of the boundary ids the file defines, as "7 (base)". */
      std::vector<std::string> boundary_names;

      /**
       * Fill @p tria (empty) with the mesh: cells' material ids are their
       * parts, boundary faces get their ids (faces that the file tags but
       * that lie inside the mesh are left alone). Throws MeshFileError for a
       * cell whose corners' Jacobians differ in sign (tangled) or are all
       * negative while others' are positive (inverted). A mesh whose every
       * cell is numbered the other way round is mirrored to deal.II's order.
       */
      void
      create_triangulation(dealii::Triangulation<3> &tria) const;

      /** One line for the run's log: cells, parts, boundary ids. */
      std::string
      summary() const;
    };

    /**
     * Gmsh ASCII files, formats 2.2 and 4.1: 8-node hexahedra (type 5) and
     * 4-node quadrilaterals (type 3). Physical volumes become the parts,
     * named from $PhysicalNames ("volume <tag>" otherwise), in the order of
     * their tags; physical surfaces tag boundary faces with their tag.
     */
    ImportedMesh
    read_gmsh(const std::string &file);

    /**
     * Abaqus input decks (flat, or one part with one instance): *NODE,
     * *ELEMENT of types C3D8, C3D8R, C3D8I, C3D8H, C3D8RH, SC8R, *ELSET
     * (also GENERATE), *SURFACE of element faces S1-S6. Parts: the element
     * sets of *SOLID SECTION (else of the *ELEMENT lines); surfaces are
     * boundary ids 1, 2, ... in the order of the file.
     */
    ImportedMesh
    read_abaqus(const std::string &file);

    /**
     * VTK XML unstructured grids (.vtu), data in ASCII or uncompressed
     * inline base64 binary: hexahedra (VTK type 12) are the cells, quads
     * (type 9) boundary faces. The integer cell-data array @p part_array
     * gives parts (cells) and boundary ids (quads); without it one part.
     */
    ImportedMesh
    read_vtu(const std::string &file, const std::string &part_array);

    /**
     * Legacy VTK files (.vtk, versions up to 5.1, ASCII) of an unstructured
     * grid: cells and parts as for read_vtu(), the part array a SCALARS or
     * FIELD array of CELL_DATA.
     */
    ImportedMesh
    read_vtk_legacy(const std::string &file, const std::string &part_array);
  } // namespace Geometry
} // namespace IceImpact
