#pragma once

// The prism striking the FPSO collision window of solid shells, shared by
// the hull tests (mpi_hull_collision, restart_hull_collision):
// prm/fpso/prism_window.prm (20 250 hexahedra of ice, 13 500 solid shells
// with selective mass scaling), the prism started 3 mm from the outer
// plating, so that it is in contact within a few steps.

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <fstream>
#include <sstream>
#include <string>

namespace testing
{
  using namespace IceImpact;

  /** The scenario, output to @p directory; @p extra is parameter-file text appended (later entries win). */
  inline Collision::Run
  prism_window(const std::string &directory, const std::string &extra = "")
  {
    std::ifstream      file(std::string(ICE_IMPACT_SOURCE_DIR) + "/prm/fpso/prism_window.prm");
    std::ostringstream text;
    text << file.rdbuf();
    dealii::ParameterHandler prm;
    read_parameters(prm, text.str() + R"(
      subsection Bodies
        subsection iceberg
          subsection Placement
            set Translation = -2.601, 0, 0
          end
        end
      end
      subsection Output
        set Directory = )" + directory + R"(
      end
    )" + extra, false);
    Collision::Run run;
    run.parse_parameters(prm);
    return run;
  }
} // namespace testing
