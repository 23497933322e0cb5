#pragma once

// A 2x2x2 patch of hexahedra on 27 nodes (a 3x3x3 lattice of spacing 0.5,
// optionally perturbed), laid out as the element kernel expects: node n's
// components at 3n, 3n+1, 3n+2; shared by the kernel-level tests.

#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/hexahedron.h>

#include <random>
#include <vector>

namespace testing
{
  struct PatchMesh
  {
    std::vector<double>                 X; ///< reference positions, 27 x 3
    IceImpact::Solver::ElementArrays    elements;
    static constexpr unsigned int       centre = 13;

    explicit PatchMesh(const double jitter_amplitude, const unsigned int seed = 7)
      : X(27 * 3)
    {
      std::mt19937                           rng(seed);
      std::uniform_real_distribution<double> jitter(-jitter_amplitude, jitter_amplitude);
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int j = 0; j < 3; ++j)
          for (unsigned int i = 0; i < 3; ++i)
            {
              const unsigned int n = i + 3 * j + 9 * k;
              X[3 * n + 0]         = 0.5 * i + jitter(rng);
              X[3 * n + 1]         = 0.5 * j + jitter(rng);
              X[3 * n + 2]         = 0.5 * k + jitter(rng);
            }
      elements.resize(8);
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int j = 0; j < 2; ++j)
          for (unsigned int i = 0; i < 2; ++i)
            {
              const unsigned int e = i + 2 * j + 4 * k;
              for (unsigned int c = 0; c < 8; ++c)
                elements.nodes[e][c] =
                  3 * ((i + (c & 1)) + 3 * (j + ((c >> 1) & 1)) + 9 * (k + ((c >> 2) & 1)));
              elements.density[e] = 900;
              elements.hourglass[e].fill(0.);
              elements.reference_volume[e] = volume(e, X);
            }
    }

    /** Exact volume of element @p e at nodal positions @p x. */
    double
    volume(const unsigned int e, const std::vector<double> &x) const
    {
      double p[8][3], a[8][3], g[8][3];
      for (unsigned int I = 0; I < 8; ++I)
        for (unsigned int c = 0; c < 3; ++c)
          p[I][c] = x[elements.nodes[e][I] + c];
      IceImpact::Solver::Hexahedron::to_modes(p, a);
      return IceImpact::Solver::Hexahedron::volume_gradient(a, g);
    }
  };
} // namespace testing
