// Tensile erosion in a temperature-gradient ice cube is the model, not an
// artefact (doc/ice_model.md, "Temperature-gradient cube: tensile
// erosion"). Quarter model (symmetry planes x = 0, y = 0, frictionless
// support z = 0) of a 0.2 m cube, 20 mm elements, crushed at 0.2 m/s by a
// frictionless rigid plate on z = 0.2 m; temperature linear in depth from
// -1 C at the crushed face to -16 C at the far face (prm/gradient_cube_quarter.prm
// on a coarser mesh). References:
//  - elasticity does not depend on temperature, so until the first point
//    yields the cube is in uniaxial stress: lateral stress below 5 % of the
//    axial one once that exceeds 3 MPa (before, the impact wave is in
//    uniaxial strain; what remains is elastic ringing);
//  - the first point to yield is in the warmest row, when the axial stress
//    (plate force / area) reaches the uniaxial compressive strength of Table
//    1 ice at its temperature (doc/ice_model.md, linear interpolation in T),
//    within 3 %;
//  - equilibrium: with free or frictionless faces the volume integral of
//    the lateral stress vanishes, ∫ σxx dV = ∮ t_x x dA = 0, so the lateral
//    stress that plastic flow of the warm ice creates is self-equilibrated:
//    |∫ σxx dV| < 3 % of ∫ |σxx| dV, compressive in the warm top quarter,
//    tensile in the cold bottom half;
//  - the first tensile failure is in the cold half (T < -8.5 C) in lateral
//    tension (σxx + σyy > 0), after the warm ice has yielded;
//  - control: the uniform -16 C cube stays in uniaxial stress and never
//    fails in tension; with the non-dilatant flow rule (no plastic volume
//    change) tension still erodes the core, but later.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  // Uniaxial compressive strength of Table 1 ice at T (doc/ice_model.md):
  // J2 = σ²/3 = a0 + a1 σ/3 + a2 σ²/9 at p = σ/3.
  double
  uniaxial_strength(const double T)
  {
    const double t[4] = {-1, -6, -11, -16}, a0[4] = {22.794, 31.736, 39.366, 65.921},
                 a1[4] = {2.051, 2.856, 3.542, 5.932}, a2[4] = {-0.02279, -0.03174, -0.03937, -0.06592};
    unsigned int k = 0;
    while (k < 2 && T < t[k + 1])
      ++k;
    const double w = std::clamp((T - t[k]) / (t[k + 1] - t[k]), 0., 1.);
    const double A0 = a0[k] + w * (a0[k + 1] - a0[k]), A1 = a1[k] + w * (a1[k + 1] - a1[k]),
                 A2 = a2[k] + w * (a2[k + 1] - a2[k]);
    const double qa = 1. / 3 - A2 / 9, qb = -A1 / 3, qc = -A0;
    return 1e6 * (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  }

  struct Result
  {
    double       worst_elastic_lateral = 0; // max |σxx|/|σzz| before the first yield
    double       first_yield_T = 0, first_yield_axial = 0, first_yield_z = 0;
    bool         yielded = false;
    double       tension_strain = -1, tension_T = 0, tension_lateral = 0;
    double       equilibrium = 0, warm_lateral = 0, cold_lateral = 0;
    unsigned int n_tension = 0;
  };

  Result
  run(const std::string &temperature, const std::string &flow_rule, const double end_time)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(R"(
      set Mode = collision
      subsection Bodies
        subsection iceberg
          set Shape = block
          set Held boundary ids = 0, 1, 2, 3, 4
          subsection Shapes
            subsection block
              set Size = 0.1, 0.1, 0.2
              set Element size = 0.02
            end
          end

          subsection Boundary conditions
            set Symmetry planes = x 0; y 0; z 0
          end
        end
      end

      subsection Contact
        set Friction coefficient = 0
        subsection rigid plate
          set Point = 0, 0, 0.2
          set Normal = 0, 0, -1
          set Velocity = 0, 0, -0.2
        end
      end
    )" + temperature);
    prm.enter_subsection("Bodies");
    prm.enter_subsection("iceberg");
    prm.enter_subsection("Material models");
    prm.enter_subsection("tsai-wu ice");
    prm.set("Flow rule", flow_rule);
    // The paper's local criterion: its first tensile failure is what is checked.
    prm.enter_subsection("Failure");
    prm.set("Nonlocal length", "0");
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
    prm.enter_subsection("Time");
    prm.set("End time", end_time);
    prm.leave_subsection();
    Collision::Run run;
    run.parse_parameters(prm);
    auto solver = run.make_solver(MPI_COMM_WORLD);

    Result       r;
    const double area = 0.1 * 0.1;
    // Previous step's stress per cell (serial test: cells are local).
    const unsigned int n_cells = solver->get_dof_handler().get_triangulation().n_active_cells();
    std::vector<dealii::SymmetricTensor<2, 3>> previous(n_cells);
    std::vector<double>                        temperature_of(n_cells), z_of(n_cells);
    std::vector<char>                          failed(n_cells, 0);
    while (!solver->finished())
      {
        const double axial = std::abs(solver->contact_report(false).normal_force) / area;
        auto &       elements = solver->get_elements();
        const auto & cells    = solver->get_element_cells();
        double       lateral_max = 0, max_ep = 0, integral = 0, absolute = 0, warm = 0, cold = 0;
        double       warm_volume = 0, cold_volume = 0;
        int          yielding = -1;
        for (unsigned int e = 0; e < elements.size(); ++e)
          {
            const auto &       state = elements.states[e];
            const unsigned int c     = cells[e]->active_cell_index();
            const double       z = cells[e]->center()[2], V = elements.reference_volume[e];
            previous[c]       = state.stress;
            temperature_of[c] = state.temperature;
            z_of[c]           = z;
            if (state.failed)
              continue;
            lateral_max = std::max({lateral_max, std::abs(state.stress[0][0]),
                                    std::abs(state.stress[1][1])});
            if (state.equivalent_plastic_strain > max_ep)
              max_ep = state.equivalent_plastic_strain, yielding = e;
            integral += state.stress[0][0] * V;
            absolute += std::abs(state.stress[0][0]) * V;
            if (z > 0.15)
              warm += state.stress[0][0] * V, warm_volume += V;
            if (z < 0.1)
              cold += state.stress[0][0] * V, cold_volume += V;
          }
        if (max_ep == 0 && axial > 3e6) // past the impact transient (uniaxial strain)
          r.worst_elastic_lateral = std::max(r.worst_elastic_lateral, lateral_max / axial);
        if (max_ep > 0 && !r.yielded)
          {
            r.yielded           = true;
            r.first_yield_T     = elements.states[yielding].temperature;
            r.first_yield_z     = cells[yielding]->center()[2];
            r.first_yield_axial = axial;
          }
        const double strain         = 0.2 * solver->get_time() / 0.2;
        const auto   tension_before = solver->n_failed_in_tension();
        solver->advance();
        if (solver->n_failed_in_tension() > tension_before && r.tension_strain < 0)
          {
            r.tension_strain = strain;
            r.equilibrium    = absolute > 0 ? std::abs(integral) / absolute : 0;
            r.warm_lateral   = warm / warm_volume;
            r.cold_lateral   = cold / cold_volume;
            // The first element to fail (the coldest if several): its
            // stress one step before.
            const auto &after       = solver->get_elements();
            const auto &after_cells = solver->get_element_cells();
            r.tension_T             = 1e9;
            for (unsigned int e = 0; e < after.size(); ++e)
              {
                const unsigned int c = after_cells[e]->active_cell_index();
                if (after.states[e].failed && !failed[c] && temperature_of[c] < r.tension_T)
                  {
                    r.tension_T       = temperature_of[c];
                    r.tension_lateral = 0.5 * (previous[c][0][0] + previous[c][1][1]);
                  }
              }
          }
        for (unsigned int e = 0; e < solver->get_elements().size(); ++e)
          if (solver->get_elements().states[e].failed)
            failed[solver->get_element_cells()[e]->active_cell_index()] = 1;
      }
    r.n_tension = solver->n_failed_in_tension();
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string gradient = R"(
    subsection Bodies
      subsection iceberg
        subsection Temperature profile
          set Model = linear
          set Surface temperature = -1
          set Core temperature = -16
          set Profile depth = 0.2
        end
      end
    end
  )";
  const Result g = run(gradient, "associated", 0.03);
  check(g.worst_elastic_lateral < 0.05,
        "gradient: uniaxial stress until the first yield (lateral / axial stress " + fmt(g.worst_elastic_lateral, 3) + ")");
  const double strength = uniaxial_strength(g.first_yield_T);
  check(g.first_yield_z > 0.18 && testing::relatively_close(g.first_yield_axial, strength, 0.03),
        "gradient: first yield in the warmest row (T = " + fmt(g.first_yield_T, 3) +
          " C) at axial stress " + fmt(g.first_yield_axial / 1e6, 3) +
          " MPa, uniaxial strength there " + fmt(strength / 1e6, 4) + " MPa (within 3 %)");
  check(g.tension_strain > 0, "gradient: tensile erosion at nominal strain " +
                                fmt(100 * g.tension_strain, 3) + " % (" +
                                std::to_string(g.n_tension) + " elements by the end, 3 %)");
  check(g.tension_T < -8.5 && g.tension_lateral > 0,
        "gradient: first tensile failure in the cold half (T = " + fmt(g.tension_T, 3) +
          " C), in lateral tension (mean of sxx, syy = " + fmt(g.tension_lateral / 1e6, 3) +
          " MPa one step before)");
  check(g.equilibrium < 0.03,
        "gradient: lateral stress self-equilibrated, |int sxx dV| / int |sxx| dV = " +
          fmt(g.equilibrium, 2) + " < 3 %");
  check(g.warm_lateral < 0 && g.cold_lateral > 0,
        "gradient: lateral stress " + fmt(g.warm_lateral / 1e6, 3) + " MPa in the warm top quarter, " +
          fmt(g.cold_lateral / 1e6, 3) + " MPa in the cold bottom half");

  const Result u = run(R"(
    subsection Bodies
      subsection iceberg
        subsection Temperature profile
          set Model = constant
          set Surface temperature = -16
        end
      end
    end
  )", "associated", 0.03);
  check(u.n_tension == 0 && u.worst_elastic_lateral < 0.05,
        "uniform -16 C: uniaxial stress (" + fmt(u.worst_elastic_lateral, 3) + "), no tensile failure to 3 % (" + std::to_string(u.n_tension) + ")");

  const Result n = run(gradient, "non-dilatant", 0.03);
  check(n.tension_strain > g.tension_strain,
        "gradient, non-dilatant flow: tensile erosion later, at " + fmt(100 * n.tension_strain, 3) +
          " % (associated " + fmt(100 * g.tension_strain, 3) + " %)");
  return testing::finish();
}
