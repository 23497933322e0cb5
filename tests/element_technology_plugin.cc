// An element technology registered in this file, touching no solver file
// (doc/extending.md, "Element technologies"): a small-strain, linear
// elastic hexahedron integrated at 2 x 2 x 2 Gauss points in total form,
// σ = λ tr ε I + 2μ ε with ε from the total displacement, written here from
// the shape functions alone. It and the library's 'fully integrated
// hexahedron' must pass
// - the patch test: a distorted 2x2x2 patch under u = A x, every element
//   with the exact uniform stress (small strain: sym A; finite deformation:
//   sym of A (I + A/2)^-1 on the mid-step configuration) and the interior
//   node in equilibrium;
// - the dilatational wave speed of the confined bar of elastic_wave_speed,
//   run through the parameter file with 'Element technology' set to the
//   technology's name: c_p = sqrt((λ + 2μ)/ρ) within 2 %, and behind the
//   front the imposed particle velocity and the stress ρ c_p v.

#include <deal.II/base/mpi.h>

#include <ice_impact/material/linear_elastic.h>
#include <ice_impact/solver/element_technology.h>

#include <cmath>

#include "confined_bar_wave.h"
#include "patch_mesh.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  /** The test's technology: total small-strain elasticity at the eight Gauss points of the reference cell. */
  class SmallStrainHexahedron : public Solver::ElementTechnology
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &)
    {}

    Solver::KernelTotals
    internal_forces(const Material::Interface &model, const Solver::ElementSettings &, const double,
                    const Solver::NodalView &nodal, Solver::ElementArrays &elements, const unsigned int begin,
                    const unsigned int end) const override
    {
      const double lambda = model.lame_lambda(), mu = 0.5 * (model.p_wave_modulus() - model.lame_lambda());
      for (unsigned int e = begin; e < end; ++e)
        {
          double X[8][3], u[8][3];
          Solver::gather(nodal.reference_position, elements.nodes[e], X);
          Solver::gather(nodal.displacement, elements.nodes[e], u);
          dealii::SymmetricTensor<2, 3> mean;
          double                        f[8][3] = {}, energy = 0, volume = 0;
          for (unsigned int k = 0; k < 8; ++k)
            {
              // Reference point ξ_a = ±1/√3; vertex I at ξ_a = ±1 by bit a.
              dealii::Tensor<1, 3> xi;
              for (unsigned int a = 0; a < 3; ++a)
                xi[a] = (k & (1u << a) ? 1. : -1.) / std::sqrt(3.);
              dealii::Tensor<1, 3> dN[8];
              dealii::Tensor<2, 3> J;
              for (unsigned int I = 0; I < 8; ++I)
                {
                  dealii::Tensor<1, 3> corner;
                  for (unsigned int a = 0; a < 3; ++a)
                    corner[a] = I & (1u << a) ? 1. : -1.;
                  for (unsigned int a = 0; a < 3; ++a)
                    {
                      dN[I][a] = corner[a] / 8;
                      for (unsigned int b = 0; b < 3; ++b)
                        if (b != a)
                          dN[I][a] *= 1 + corner[b] * xi[b];
                    }
                  for (unsigned int i = 0; i < 3; ++i)
                    for (unsigned int a = 0; a < 3; ++a)
                      J[i][a] += X[I][i] * dN[I][a];
                }
              const double               dV = dealii::determinant(J);
              const dealii::Tensor<2, 3> Ji = dealii::invert(J);
              dealii::Tensor<1, 3>       grad[8];
              dealii::Tensor<2, 3>       H; // ∂u/∂X
              for (unsigned int I = 0; I < 8; ++I)
                {
                  grad[I] = dN[I] * Ji; // ∂N/∂X_j = Σ_a dN_a (J⁻¹)_{aj}
                  for (unsigned int i = 0; i < 3; ++i)
                    for (unsigned int j = 0; j < 3; ++j)
                      H[i][j] += u[I][i] * grad[I][j];
                }
              const dealii::SymmetricTensor<2, 3> strain = dealii::symmetrize(H);
              const dealii::SymmetricTensor<2, 3> stress =
                lambda * dealii::trace(strain) * dealii::unit_symmetric_tensor<3>() + 2 * mu * strain;
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int i = 0; i < 3; ++i)
                  for (unsigned int j = 0; j < 3; ++j)
                    f[I][i] += dV * stress[i][j] * grad[I][j];
              mean += dV * stress;
              energy += 0.5 * dV * (stress * strain);
              volume += dV;
            }
          elements.states[e].stress   = mean / volume;
          elements.internal_energy[e] = energy;
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              nodal.force[elements.nodes[e][I] + c] -= f[I][c];
        }
      return {};
    }

    double
    stable_time_step(const Material::Interface &model, const Solver::NodalView &nodal,
                     const Solver::ElementArrays &elements, const unsigned int begin, const unsigned int end,
                     const bool current_configuration) const override
    {
      return Solver::stable_time_step(model, nodal, elements, begin, end, current_configuration);
    }
  };
} // namespace

ICE_IMPACT_REGISTER_ELEMENT_TECHNOLOGY(SmallStrainHexahedron, "test small-strain hexahedron",
                                       "a test's own technology (tests/element_technology_plugin.cc).")

namespace
{
  void
  patch_test(const std::string &name, const bool finite)
  {
    testing::PatchMesh patch(0.08);
    std::vector<double> &X = patch.X;
    const unsigned int   centre = testing::PatchMesh::centre;
    X[3 * centre + 0] += 0.12;
    X[3 * centre + 1] -= 0.1;
    X[3 * centre + 2] += 0.09;
    for (unsigned int e = 0; e < 8; ++e)
      patch.elements.reference_volume[e] = patch.volume(e, X);

    dealii::ParameterHandler prm;
    Material::LinearElastic::declare_parameters(prm);
    Material::LinearElastic material;
    material.parse_parameters(prm);

    const std::shared_ptr<const Solver::ElementTechnology> technology = Solver::default_element_technology(name);
    Solver::ElementArrays                                  elements   = patch.elements;
    elements.history_stride = material.history_names().size();
    elements.resize(8);
    elements.max_points = technology->points_per_element();
    for (unsigned int e = 0; e < 8; ++e)
      {
        elements.states[e] = Material::PointState();
        if (technology->points_per_element() > 0)
          elements.add_points(e, technology->points_per_element());
      }

    const double A[3][3] = {{2e-4, -1e-4, 3e-5}, {5e-5, -3e-4, 1e-4}, {-2e-4, 7e-5, 1e-4}};
    Solver::ElementSettings settings;
    settings.finite_deformation = finite;
    settings.bulk_viscosity     = false;
    const double        dt      = 1e-3;
    std::vector<double> u(27 * 3), v(27 * 3), f(27 * 3, 0.);
    for (unsigned int n = 0; n < 27; ++n)
      for (unsigned int r = 0; r < 3; ++r)
        {
          u[3 * n + r] = 0;
          for (unsigned int s = 0; s < 3; ++s)
            u[3 * n + r] += A[r][s] * X[3 * n + s];
          v[3 * n + r] = u[3 * n + r] / dt;
        }
    const Solver::NodalView view{X.data(), u.data(), v.data(), f.data()};
    technology->internal_forces(material, settings, dt, view, elements, 0, 8);

    dealii::Tensor<2, 3> At, half = dealii::unit_symmetric_tensor<3>();
    for (unsigned int r = 0; r < 3; ++r)
      for (unsigned int s = 0; s < 3; ++s)
        {
          At[r][s] = A[r][s];
          half[r][s] += 0.5 * A[r][s];
        }
    const dealii::SymmetricTensor<2, 3> strain   = dealii::symmetrize(finite ? At * dealii::invert(half) : At);
    const auto                          expected = material.elastic_constants().elastic_predictor({}, strain);
    double                              worst    = 0;
    for (unsigned int e = 0; e < 8; ++e)
      {
        worst = std::max(worst, (elements.states[e].stress - expected).norm() / expected.norm());
        for (unsigned int k = 0; k < elements.n_points[e]; ++k)
          worst = std::max(worst, (elements.points[elements.first_point[e] + k].stress - expected).norm() /
                                    expected.norm());
      }
    double interior = 0, largest = 0;
    for (unsigned int c = 0; c < 3; ++c)
      interior = std::max(interior, std::abs(f[3 * centre + c]));
    for (const double value : f)
      largest = std::max(largest, std::abs(value));
    const std::string what = name + (finite ? ", finite deformation" : ", small strain");
    check(worst < 1e-6, what + ": every element (and Gauss point) has the exact uniform stress");
    check(interior < 1e-9 * largest, what + ": interior node in equilibrium (|f| / max|f| < 1e-9)");
  }


  void
  wave_speed(const std::string &name)
  {
    const double               E = 9.5e9, nu = 0.3, rho = 900;
    const double               c_ref = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));
    const testing::BarWave wave  = testing::confined_bar_wave(name);
    check(testing::relatively_close(wave.speed, c_ref, 0.02),
          name + ": wave speed " + fmt(wave.speed, 4) + " m/s (c_p = " + fmt(c_ref, 5) + " m/s, within 2%)");
    check(testing::relatively_close(wave.velocity, 1.0, 0.02),
          name + ": particle velocity behind the front " + fmt(wave.velocity, 2) + " m/s (imposed 1)");
    check(testing::relatively_close(-wave.stress, rho * c_ref, 0.03),
          name + ": stress behind the front " + fmt(-wave.stress / 1e6, 3) + " MPa (rho c v = " +
            fmt(rho * c_ref / 1e6, 4) + " MPa)");
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check(Solver::ElementTechnologyRegistry::has("test small-strain hexahedron"),
        "the test's technology is registered beside the library's");
  // Serial, on every rank.
  patch_test("test small-strain hexahedron", false);
  for (const bool finite : {false, true})
    patch_test("fully integrated hexahedron", finite);
  for (const std::string name : {"test small-strain hexahedron", "fully integrated hexahedron"})
    wave_speed(name);
  return testing::finish();
}
