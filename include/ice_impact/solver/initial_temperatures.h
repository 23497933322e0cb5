#pragma once

#include <deal.II/dofs/dof_handler.h>

#include <ice_impact/solver/body.h>
#include <ice_impact/solver/element_arrays.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Each element's depth below its body's own exposed surface (the faces
     * not held), its temperature from the body's profile at that depth
     * (doc/temperature_profiles.md), and its material states initialised
     * with them: the element's and its stress points'. Needs the bodies'
     * serial meshes.
     */
    void
    set_initial_temperatures(const std::vector<Body> &bodies, const std::vector<Part> &parts,
                             const std::vector<typename dealii::DoFHandler<3>::active_cell_iterator> &element_cells,
                             ElementArrays &                                                          elements);
  } // namespace Solver
} // namespace IceImpact
