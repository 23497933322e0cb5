#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <ice_impact/geometry/imported_mesh.h>

#include <array>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Geometry
  {
    /**
     * A shell finite element model as a file holds it: the reference
     * surface of each plate as 4-node quadrilaterals, each of a part (a
     * plate, with its thickness), and tagged edges. extrude() makes it the
     * hexahedral mesh of solid shells, one hexahedron through the thickness
     * (doc/running.md, "Shell models").
     */
    struct ShellModel
    {
      std::string file;

      std::vector<dealii::Point<3>> vertices;

      struct Shell
      {
        /** Corners counter-clockwise about the shell's normal. */
        std::array<unsigned int, 4> vertices;
        unsigned int                part        = 0;
        unsigned long               file_number = 0;
      };
      std::vector<Shell> shells;

      std::vector<std::string> part_names{"all"};
      /** Thickness of each part from the file [m]; NaN where the file gives none. */
      std::vector<double> part_thickness;
      /**
       * Each part's offset of the nodes' surface from the mid-surface, as a
       * fraction of the thickness along the normal (Abaqus OFFSET: SPOS
       * 0.5, the nodes on the upper face; SNEG -0.5); 0 where not given.
       */
      std::vector<double> part_offset;

      struct Edge
      {
        std::array<unsigned int, 2> vertices;
        dealii::types::boundary_id  id = 0;
      };
      std::vector<Edge> edges;
      std::vector<std::string> edge_names;

      /**
       * The solid-shell mesh: each shell extruded along the normals of its
       * nodes (the mean of the normals of the shells around the node, the
       * thickness kept at a fold by 1 / cos of half its angle) from
       * -t/2 - o t to t/2 - o t about its nodes (t, o of its part; a node
       * shared by parts of different thickness takes their mean). The faces
       * on the normals' side get @p upper_id, the others @p lower_id, the
       * faces through the thickness at tagged edges the edge's id.
       * Connected shells are first oriented like the first shell of their
       * plate. Joints (T- and cross-joints at right angles, their crossings,
       * joint lines ending inside a plate) are made as the generated FPSO
       * segment's tensor grid makes them: a node at a joint becomes the
       * vertices at the faces of the plates there, strips of the through
       * plate fill the joint lines (doc/running.md, "Shell models"). Throws
       * MeshFileError for a part without thickness, plates meeting at a
       * joint at another angle than 90 degrees, a fold of more than 120
       * degrees, or a surface that cannot be oriented.
       */
      ImportedMesh
      extrude(dealii::types::boundary_id upper_id, dealii::types::boundary_id lower_id) const;

      /** One line for the run's log: shells, parts with thickness, edge ids. */
      std::string
      summary() const;
    };

    /**
     * Gmsh ASCII 2.2 or 4.1 shell models: 4-node quadrilaterals (type 3) are
     * the shells, physical surfaces their parts (named by $PhysicalNames,
     * "surface <tag>" otherwise, in the order of the tags); lines (type 1)
     * of physical curves tag edges with the curve's tag.
     */
    ShellModel
    read_gmsh_shells(const std::string &file);

    /**
     * Abaqus decks of 4-node shells (S4, S4R, S4R5, S4RS, S4RSW, SC4R...):
     * the parts are the element sets of *SHELL SECTION, each with its
     * thickness (the first value of its data line) and OFFSET (SPOS, SNEG
     * or a number); node sets (*NSET) tag the edges whose both nodes they
     * hold, as boundary ids 3, 4, ... in the order of the file.
     */
    ShellModel
    read_abaqus_shells(const std::string &file);
  } // namespace Geometry
} // namespace IceImpact
