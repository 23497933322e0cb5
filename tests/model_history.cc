// A material model with its own history runs in the solver without any
// solver change (doc/extending.md, "Material history"): the test-only model
// "history probe" below is registered in this file alone. It is linear
// elastic and keeps five history values per point: the number of its
// stress updates, the stress work density Σ ½ (σ_n + σ_{n+1}):Δε, the
// volumetric strain Σ tr Δε, the peak von Mises stress, and the point's
// depth (copied by initialize_point()).
//
// A linear-elastic cube (E = 9.5 GPa, ν = 0.3, edge L = 0.1 m, 4³
// elements, symmetry planes x = 0, y = 0, z = 0, face z = L driven at
// v = 0.05 m/s, small-strain kinematics) is stretched quasi-statically in
// uniaxial stress to ε = v t / L = 1 %. References:
//   - every point counted exactly as many updates as the solver took steps;
//   - the history's stress work, Σ V w, equals the solver's elastic energy
//     to round-off (same trapezoidal rule, V = V0 at small strain), and
//     the uniaxial-stress value ½ E ε² L³ within 1 %;
//   - the volumetric strain is (1 - 2ν) ε and the peak von Mises stress
//     E ε (monotonic loading) within 1 %;
//   - the depth history equals the point's depth;
//   - the VTU record names the five history fields.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/material/elastic_material.h>
#include <ice_impact/solver/vtu_output.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  using dealii::SymmetricTensor;

  /** Linear elasticity that records its own history (see above). */
  class HistoryProbe : public Material::ElasticMaterial
  {
  public:
    enum History : unsigned int
    {
      update_count,
      stress_work_density,
      volumetric_strain,
      peak_von_mises,
      initial_depth
    };

    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      Material::ElasticConstants::declare_parameters(prm, 900., 9.5e9, 0.3);
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      elastic.parse_parameters(prm);
    }

    std::vector<std::string>
    history_names() const override
    {
      return {"update_count", "stress_work_density_J_per_m3", "volumetric_strain",
              "peak_von_mises_Pa", "initial_depth_m"};
    }

    void
    initialize_point(const Material::PointState &state, double *history) const override
    {
      history[initial_depth] = state.depth;
    }

    void
    update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &increments,
                    const dealii::ArrayView<Material::PointState> &       states,
                    const Material::HistoryView &                         history) const override
    {
      for (unsigned int q = 0; q < states.size(); ++q)
        {
          Material::PointState &state = states[q];
          if (state.failed)
            continue;
          double *                    row = history[q];
          const SymmetricTensor<2, 3> old = state.stress;
          state.stress = elastic.elastic_predictor(old, increments[q]);
          row[update_count] += 1;
          row[stress_work_density] += 0.5 * (old + state.stress) * increments[q];
          row[volumetric_strain] += dealii::trace(increments[q]);
          row[peak_von_mises] =
            std::max(row[peak_von_mises],
                     std::sqrt(3. * Material::second_deviatoric_invariant(state.stress)));
        }
    }
  };

  std::unique_ptr<Solver::ExplicitSolver>
  make(const std::string &text)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(text);
    Collision::Run run;
    run.parse_parameters(prm);
    return run.make_solver(MPI_COMM_WORLD);
  }

  std::string
  contents(const std::string &file)
  {
    std::ifstream     in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
} // namespace

ICE_IMPACT_REGISTER_MATERIAL_MODEL(HistoryProbe,
                                   "history probe",
                                   "test-only linear elasticity with five history values")

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double L = 0.1, E = 9.5e9, nu = 0.3, speed = 0.05, strain = 0.01;
  auto         solver = make(R"(
    set Mode = collision
    subsection Bodies
      subsection iceberg
        set Shape = block
        set Material model = history probe
        subsection Shapes
          subsection block
            set Size = 0.1, 0.1, 0.1
            set Element size = 0.025
          end
        end

        subsection Boundary conditions
          set Symmetry planes = x 0; y 0; z 0
          set Driven nodes = plane z 0.1
          set Driven components = z
          set Driven velocity = 0, 0, 0.05
        end
      end
    end

    subsection Contact
      set Interfaces = none
    end
    subsection Element
      set Kinematics = small strain
    end
    subsection Time
      set End time = 0.02
    end
  )");
  while (!solver->finished())
    solver->advance();

  const auto &       elements = solver->get_elements();
  const unsigned int steps    = solver->get_step();
  bool               counted = elements.history_stride == 5, depth_kept = true;
  double             work = 0, worst_volumetric = 0, worst_peak = 0;
  const double       eps = speed * solver->get_time() / L;
  for (unsigned int e = 0; e < elements.size(); ++e)
    {
      const double *history = elements.history_row(e);
      counted    = counted && history[HistoryProbe::update_count] == steps;
      depth_kept = depth_kept && history[HistoryProbe::initial_depth] == elements.states[e].depth;
      work += elements.reference_volume[e] * history[HistoryProbe::stress_work_density];
      worst_volumetric =
        std::max(worst_volumetric,
                 std::abs(history[HistoryProbe::volumetric_strain] / ((1 - 2 * nu) * eps) - 1));
      worst_peak =
        std::max(worst_peak, std::abs(history[HistoryProbe::peak_von_mises] / (E * eps) - 1));
    }
  work                  = dealii::Utilities::MPI::sum(work, MPI_COMM_WORLD);
  const double elastic  = solver->energies().elastic;
  const double analytic = 0.5 * E * eps * eps * L * L * L;
  check(std::abs(eps - strain) < 1e-3 * strain, "stretched to " + fmt(100 * eps, 4) + " %");
  check(counted, "history stride 5; every point counted " + std::to_string(steps) +
                   " updates, the solver's step number");
  check(testing::relatively_close(work, elastic, 1e-10),
        "history stress work " + fmt(work, 6) + " J equals the solver's elastic energy " +
          fmt(elastic, 6) + " J");
  check(testing::relatively_close(work, analytic, 1e-2),
        "history stress work within 1 % of 1/2 E eps^2 L^3 = " + fmt(analytic, 5) + " J");
  check(worst_volumetric < 1e-2, "volumetric strain (1 - 2 nu) eps = " +
                                   fmt((1 - 2 * nu) * eps, 4) + " within 1 % at every point");
  check(worst_peak < 1e-2,
        "peak von Mises E eps = " + fmt(E * eps / 1e6, 4) + " MPa within 1 % at every point");
  check(depth_kept, "depth history set by initialize_point() equals the point's depth");

  const std::string record = contents(Solver::write_vtu(*solver, ".", "model_history", 0));
  bool              named  = record.find("Name=\"von_mises\"") != std::string::npos;
  for (const std::string &name : HistoryProbe().history_names())
    named = named && record.find("Name=\"" + name + "\"") != std::string::npos;
  check(named, "the VTU record names the common fields and the model's five history fields");
  return testing::finish();
}
