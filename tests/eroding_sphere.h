#pragma once

// The eroding sphere shared by the erosion tests (restart_reproduces,
// erosion_compaction, vectorized_kernel): the 1 m hemisphere of 0.2 m elements, -1 -> -16 °C,
// struck by the rigid plate at 4 m/s with eroding single-surface contact,
// a low failure strain and the paper's local failure criterion so that
// elements erode within a few hundred steps;
// and one time-history row of a solver.

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace testing
{
  using namespace IceImpact;

  /** The scenario; @p extra is parameter-file text appended to it (later entries win). */
  inline Collision::Run
  eroding_sphere(const std::string &extra = "")
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(R"(
      set Mode = collision
      subsection Bodies
        subsection iceberg
          set Shape = sphere
          subsection Shapes
            subsection sphere
              set Radius = 1
              set Element size = 0.2
            end
          end
          subsection Material models
            subsection tsai-wu ice
              subsection Failure
                # The paper's local criterion: elements erode within a few
                # hundred steps (the non-local default erodes none in this run).
                set Nonlocal length = 0
                set Initial failure strain = 0.005
              end
            end
          end
          subsection Temperature profile
            set Model = linear
            set Surface temperature = -1
            set Core temperature = -16
          end
          subsection Boundary conditions
            set Fixed nodes = boundary 1
          end
        end
      end
      subsection Contact
        set Interfaces = rigid plate, single surface
        subsection rigid plate
          set Point = 0, 0, -1
          set Velocity = 0, 0, 4
        end
      end
      subsection Time
        set End time = 1
      end
      subsection Erosion
        set Repartition imbalance = 0
      end
    )" + extra);
    Collision::Run run;
    run.parse_parameters(prm);
    return run;
  }

  /** Every quantity of a time-history row, from the solver (collective). */
  inline std::vector<double>
  time_history_row(const Solver::ExplicitSolver &solver)
  {
    const auto          e = solver.energies();
    const auto          c = solver.contact_report();
    std::vector<double> r = {solver.get_time(), solver.get_time_step(), c.penetration, c.force[0],
                             c.force[1],        c.force[2],             c.normal_force, c.nominal_area,
                             c.actual_area,     e.kinetic,              e.elastic,      e.plastic,
                             e.contact,         e.hourglass,            e.bulk_viscosity,
                             e.external_work,   e.eroded_kinetic,       e.eroded_internal,
                             e.relative_error(), double(solver.n_eroded()),
                             double(c.n_contact_nodes)};
    const auto interface_energy = solver.interface_energies();
    for (unsigned int k = 0; k < interface_energy.size(); ++k)
      {
        r.push_back(interface_energy[k]);
        r.push_back(solver.interface_report(k).n_contact_nodes);
      }
    for (const auto &p : solver.part_energies())
      r.insert(r.end(), {p.internal, p.plastic, p.eroded});
    return r;
  }

  /**
   * The largest difference between two time histories of time_history_row(),
   * column by column relative to the column's peak in @p reference; 1e300
   * if they differ in length. Skipped: the transverse forces (round-off
   * noise) and the balance error (itself a difference).
   */
  inline double
  worst_column_difference(const std::vector<std::vector<double>> &reference,
                          const std::vector<std::vector<double>> &other)
  {
    if (reference.size() != other.size() || reference.empty())
      return 1e300;
    double worst = 0;
    for (unsigned int j = 0; j < reference[0].size(); ++j)
      {
        if (j == 3 || j == 4 || j == 18)
          continue;
        double peak = 0;
        for (const auto &r : reference)
          peak = std::max(peak, std::abs(r[j]));
        for (unsigned int i = 0; i < reference.size(); ++i)
          if (peak > 0)
            worst = std::max(worst, std::abs(reference[i][j] - other[i][j]) / peak);
      }
    return worst;
  }
} // namespace testing
