// The speed of a tensile failure front (doc/ice_model.md, "Tensile failure
// at crack speed"): an edge-notched strip of Tsai-Wu ice, 1.0 x 0.3 x
// 0.05 m, 50 mm elements, the crack plane y = 0 a symmetry plane, a notch of
// three elements at x < 0.15 m, pulled by a tension on its face y = 0.3 m
// ramped to 8 MPa over 10 ms (damped by 'Mass damping'). The row of
// elements on the crack plane fails from the notch tip outwards. Measured:
// the failure time of each element of the row, hence the speed of the front
// (distance over time from the first to the last failure of the row).
// Reference: the same run at 'Safety factor' 0.9 and 0.45 -- with 'erode
// (crack speed)' the first failure and the front's passage at x = 0.6 m
// agree within 5 % and the crack stops at the same element within one.
// With 'Nonlocal length' = h (one element) the paper's instant erosion at
// safety factor 0.9 and 0.45: the crack crosses the whole ligament at both,
// passes x = 0.6 m within 5 % and runs below the Rayleigh wave speed.
// Printed, not checked: the front speed against v_c = 0.3 c_R (c_R from
// Viktorov's approximation). The front runs at about 1.2 v_c: an element
// ahead of the tip meets the cut-off, and starts to fade, before the tip
// element has gone, so v_c bounds the time an element takes, not yet the
// front (doc/ice_model.md). Also printed: instant erosion at both steps,
// whose crack stops after 8 and 6 elements.
#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <map>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double h = 0.05, notch = 0.15;

  struct Front
  {
    std::map<double, double> failure_time; ///< by element centre x, of the row on the crack plane
    double                   first = -1, last = -1, x_first = 0, x_last = 0, at_06 = -1;
  };

  Front
  run(const std::string &tensile_failure, const double safety, const double nonlocal_length = 0)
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
              set Size = 1.0, 0.3, 0.05
              set Element size = 0.05
            end
          end
          subsection Material models
            subsection tsai-wu ice
              subsection Failure
                set Tensile failure = )" + tensile_failure + R"(
                set Nonlocal length = )" + std::to_string(nonlocal_length) + R"(
              end
            end
          end
          subsection Boundary conditions
            set Symmetry planes = y 0
            set Pressure boundaries = 3
            set Pressure = -8e6 * t / 0.01
            set Mass damping = 2000
          end
        end
      end
      subsection Contact
        set Interfaces = none
      end
      subsection Time
        set End time = 0.01
        set Safety factor = )" + std::to_string(safety) + R"(
      end
      subsection Erosion
        set Initially eroded = box 0 0 0 0.15 0.05 0.05
      end
    )");
    Collision::Run run;
    run.parse_parameters(prm);
    auto  solver = run.make_solver(MPI_COMM_WORLD);
    Front front;
    while (!solver->finished())
      {
        solver->advance();
        const auto &elements = solver->get_elements();
        const auto &X        = solver->get_reference_position();
        for (unsigned int e = 0; e < elements.size(); ++e)
          if (elements.states[e].failed)
            {
              dealii::Point<3> centre;
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int c = 0; c < 3; ++c)
                  centre[c] += X.local_element(elements.nodes[e][I] + c) / 8;
              if (centre[1] < h && front.failure_time.count(centre[0]) == 0)
                front.failure_time[centre[0]] = solver->get_time();
            }
      }
    for (const auto &[x, t] : front.failure_time)
      {
        if (front.first < 0 || t < front.first)
          front.first = t, front.x_first = x;
        if (t > front.last)
          front.last = t, front.x_last = x;
        if (x > 0.6 && (front.at_06 < 0 || t < front.at_06))
          front.at_06 = t;
      }
    return front;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  constexpr double E = 9.5e9, nu = 0.3, rho = 900;
  const double     c_s = std::sqrt(E / (2 * (1 + nu)) / rho);
  const double     v_c = 0.3 * c_s * (0.862 + 1.14 * nu) / (1 + nu);
  const auto       speed = [](const Front &f) {
    return f.last > f.first ? std::abs(f.x_last - f.x_first) / (f.last - f.first) : 1e300;
  };

  for (const double safety : {0.9, 0.45})
    {
      const Front instant = run("erode", safety);
      testing::log() << "      erode, safety factor " << safety << ": " << instant.failure_time.size()
                     << " elements of the row fail, the first at " << fmt(instant.first * 1e3, 4)
                     << " ms, front " << fmt(speed(instant), 3) << " m/s, at x = 0.6 m "
                     << fmt(instant.at_06 * 1e3, 4) << " ms\n";
    }
  const Front a = run("erode (crack speed)", 0.9), b = run("erode (crack speed)", 0.45);
  testing::log() << "      erode (crack speed): the front runs at " << fmt(speed(a), 3) << " / "
                 << fmt(speed(b), 3) << " m/s, v_c = " << fmt(v_c, 3) << " m/s\n";
  check(a.failure_time.size() >= 5 && testing::relatively_close(b.first, a.first, 0.05) && a.at_06 > 0 &&
          testing::relatively_close(b.at_06, a.at_06, 0.05) && std::abs(a.x_last - b.x_last) <= 1.01 * h,
        "erode (crack speed), safety factor 0.9 / 0.45: first failure " + fmt(a.first * 1e3, 4) + " / " +
          fmt(b.first * 1e3, 4) + " ms, front at x = 0.6 m " + fmt(a.at_06 * 1e3, 4) + " / " +
          fmt(b.at_06 * 1e3, 4) + " ms (within 5 %), the crack stops at x = " + fmt(a.x_last, 3) + " / " +
          fmt(b.x_last, 3) + " m (within one element)");
  // A non-local tensile test over l = h (doc/ice_model.md, "Non-local
  // tension"): instant erosion whose crack no longer depends on the step.
  const double c_R = v_c / 0.3;
  const Front  c = run("erode", 0.9, h), d = run("erode", 0.45, h);
  check(c.failure_time.size() >= 16 && d.failure_time.size() >= 16 && c.at_06 > 0 &&
          testing::relatively_close(d.at_06, c.at_06, 0.05) && std::abs(c.x_last - d.x_last) <= 1.01 * h &&
          speed(c) < c_R && speed(d) < c_R,
        "erode, Nonlocal length = h, safety factor 0.9 / 0.45: " + std::to_string(c.failure_time.size()) +
          " / " + std::to_string(d.failure_time.size()) + " elements of the row fail (of 17), front at x = 0.6 m " +
          fmt(c.at_06 * 1e3, 4) + " / " + fmt(d.at_06 * 1e3, 4) + " ms (within 5 %), " + fmt(speed(c), 3) +
          " / " + fmt(speed(d), 3) + " m/s below c_R = " + fmt(c_R, 4) + " m/s");
  const Front e = run("erode (crack speed)", 0.9, h), f = run("erode (crack speed)", 0.45, h);
  testing::log() << "      erode (crack speed), Nonlocal length = h: the front runs at " << fmt(speed(e), 3)
                 << " / " << fmt(speed(f), 3) << " m/s, v_c = " << fmt(v_c, 3) << " m/s\n";
  return testing::finish();
}
