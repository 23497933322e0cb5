#pragma once

#include <deal.II/base/point.h>

#include <ice_impact/solver/body.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /** A node of one body inside the mesh of another. */
    struct Overlap
    {
      unsigned int      inner = 0; ///< body whose node it is
      unsigned int      outer = 0; ///< body whose mesh holds it
      double            depth = 0; ///< distance to the outer body's boundary [m]; 0: none
      dealii::Point<3>  point;
    };

    /**
     * The deepest node of any body inside another body's mesh (in a cell of
     * it, however deep), from the bodies' serial meshes at t = 0; depth 0
     * if the bodies do not overlap. Contact can only push apart what
     * overlaps by less than its 'Maximum penetration', so the solver
     * refuses any overlap (doc/running.md, "Contact, cuts and initial
     * velocities"). A cell R-tree per body keeps it O(n log n).
     */
    Overlap
    deepest_overlap(const std::vector<Body> &bodies);
  } // namespace Solver
} // namespace IceImpact
