#pragma once

#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/solver/vtu_selection.h>

#include <string>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Write the current state of @p solver as VTU/PVTU (collective): the
     * nodal displacement and velocity, and per element the stresses and
     * invariants, temperature, depth, part, rank, damage, non-local
     * pressure, stress and hourglass work per volume and the material
     * models' history fields (doc/running.md, "VTU fields and series"),
     * those that @p selection names, of the bodies it names. Eroded cells
     * are not written. Returns the .pvtu name.
     */
    std::string
    write_vtu(const ExplicitSolver &solver, const std::string &directory, const std::string &basename,
              const unsigned int counter, const VtuSelection &selection = VtuSelection());
  } // namespace Solver
} // namespace IceImpact
