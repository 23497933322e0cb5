// Size-regularised strain criterion (doc/ice_model.md, "Size-regularised
// strain criterion"), one element: a cube of Tsai-Wu ice, h = 0.1 m, an
// eighth of a larger cube (symmetry planes x = y = z = 0), crushed in
// uniaxial compression by its top face driven at 1 m/s, flows plastically
// until the strain criterion of paper Eq. (2) removes it. Reference: Eq. (2)
// itself, evaluated here from the element's pressure -- the element fails
// in the first step in which ε_eq h / h_ref exceeds ε_f(p) = 0.01 +
// (p / 10⁸ Pa - 0.6)², so its ε_eq in the step before lies below
// ε_f(p) h_ref / h by at most one step's change (of ε_eq and of ε_f(p)):
//  - without regularisation ('Regularisation size = 0'): at ε_f(p);
//  - h_ref = 0.05 m (h / h_ref = 2): at half of it;
//  - h_ref = 0.08 m (h / h_ref = 1.25): at 0.8 of it.
// And the crushing displacement at failure scales as h_ref: the runs at
// h_ref = 0.05 and 0.08 m fail at top-face travels in the ratio of their
// failure strains.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/material/material_model.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  struct Result
  {
    double strain = 0, increment = 0, pressure = 0, previous_pressure = 0, travel = 0;
    bool   failed = false;
  };

  Result
  crush(const double regularisation_size)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(R"(
      set Mode = collision
      subsection Bodies
        subsection iceberg
          set Shape = block
          subsection Shapes
            subsection block
              set Size = 0.1, 0.1, 0.1
              set Element size = 0.1
            end
          end
          subsection Material models
            subsection tsai-wu ice
              subsection Failure
                # The element's own values: the size-regularised local criterion.
                set Nonlocal length = 0
                set Regularisation size = )" + std::to_string(regularisation_size) + R"(
              end
            end
          end
          subsection Boundary conditions
            set Symmetry planes = x 0; y 0; z 0
            set Driven nodes = boundary 5
            set Driven velocity = 0, 0, -1
            set Initial velocity = 0, 0, 0
          end
        end
      end
      subsection Contact
        set Interfaces = none
      end
      subsection Time
        set End time = 0.09
      end
    )");
    Collision::Run run;
    run.parse_parameters(prm);
    auto   solver = run.make_solver(MPI_COMM_WORLD);
    Result r;
    while (!solver->finished())
      {
        const double before = solver->get_elements().states[0].equivalent_plastic_strain;
        solver->advance();
        const auto &elements = solver->get_elements();
        if (elements.size() == 0 || elements.states[0].failed)
          {
            r.failed = true;
            break;
          }
        r.increment = elements.states[0].equivalent_plastic_strain - before;
        r.strain    = elements.states[0].equivalent_plastic_strain;
        r.previous_pressure = r.pressure;
        r.pressure  = Material::pressure(elements.states[0].stress);
        r.travel    = solver->get_time(); // at 1 m/s
      }
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  constexpr double h = 0.1;
  double           travel[2] = {0, 0}, target[2] = {0, 0};
  unsigned int     k = 0;
  for (const double h_ref : {0., 0.05, 0.08})
    {
      const Result r      = crush(h_ref);
      const double scale  = h_ref > 0 ? h / h_ref : 1.;
      const auto   eps_f_of = [&](const double p) { return (0.01 + std::pow(p / 1e8 - 0.6, 2)) / scale; };
      const double eps_f    = eps_f_of(r.pressure);
      // In one step ε_eq grows by the increment and ε_f(p) h_ref / h moves with p.
      const double step     = r.increment + std::abs(eps_f - eps_f_of(r.previous_pressure));
      const bool   within   = r.failed && r.strain <= eps_f + 1e-12 && eps_f - r.strain <= step + 1e-12;
      check(within, "h_ref = " + fmt(h_ref, 3) + " m: fails at eps_eq = " + fmt(r.strain, 5) +
                      " (the step before), eps_f(p) h_ref / h = " + fmt(eps_f, 5) + " at p = " +
                      fmt(r.pressure / 1e6, 4) + " MPa (within one step's change, " + fmt(step, 2) + ")");
      if (h_ref > 0)
        {
          travel[k] = r.travel;
          target[k] = eps_f;
          ++k;
        }
    }
  check(std::abs(travel[0] / travel[1] - target[0] / target[1]) < 0.1 * target[0] / target[1],
        "the crushing travel at failure scales with h_ref: " + fmt(travel[0] / travel[1], 4) +
          " against the failure strains' " + fmt(target[0] / target[1], 4));
  return testing::finish();
}
