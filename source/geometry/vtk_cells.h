#pragma once

// The cells of a VTK unstructured grid, as both VTK formats (XML .vtu and
// legacy .vtk) hold them, into an ImportedMesh: hexahedra are cells,
// quadrilaterals boundary faces, an integer cell-data array their parts
// and boundary ids.

#include <ice_impact/geometry/imported_mesh.h>

#include <set>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Geometry
  {
    class VtkCells
    {
    public:
      VtkCells(ImportedMesh &mesh, const std::string &part_array);

      /**
       * One block of cells: @p offsets are the ends of each cell's corners
       * in @p connectivity, which numbers the points from @p first_vertex;
       * @p values the part array (empty if the block has none).
       */
      void
      add(const std::vector<double> &connectivity, const std::vector<double> &offsets,
          const std::vector<double> &types, const std::vector<double> &values, unsigned int first_vertex);

      /** The parts from the values seen: call once after the last add(). */
      void
      finish();

    private:
      ImportedMesh                                    &mesh;
      const std::string                                part_array;
      std::vector<std::pair<ImportedMesh::Cell, long>> cells; // with the part array's value
      std::set<long>                                   surface_ids;
      unsigned long                                    cell_number = 0;
      bool                                             has_parts   = false;
    };
  } // namespace Geometry
} // namespace IceImpact
