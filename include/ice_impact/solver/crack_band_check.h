#pragma once

#include <ice_impact/solver/body.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/element_sets.h>

#include <mpi.h>

#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Warn, per body of a crack-band material, of the elements too large to
     * soften without snap-back (h_e ≥ 2 G_f K / σ_t², doc/ice_model.md,
     * "Crack band"): how many, of how many, and the limit. Collective.
     */
    void
    warn_of_crack_band_snap_back(const std::vector<Body> &bodies, const ElementSets &sets,
                                 const ElementArrays &elements, const MPI_Comm communicator);
  } // namespace Solver
} // namespace IceImpact
