// VTU fields, bodies and series (doc/running.md, "VTU fields and
// series"): an eroding iceberg struck by a heavy elastic plate (12 x 12 x 1
// elements), written as three series -- 'solution' with only the
// displacement and the von Mises stress of the plate every 4 ms, 'ice' with
// the stresses and the ice model's history fields of the iceberg every
// 2.5 ms, and 'whole' with everything at the start and the end. References,
// read back from the .pvd/.pvtu/.vtu files:
//  - each series' files hold exactly the arrays it asks for (the 'history'
//    group is the names the material model declares);
//  - 'solution' shows the plate's 144 cells, 'ice' the iceberg's: at the
//    start, 'whole' minus the plate's;
//  - snapshot counts from the intervals over the 10 ms run: the start, each
//    interval passed before the end, and the end (4 and 5; 'whole' 2).
// Run on 1 and 2 ranks (the cells of all pieces of a snapshot counted).

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/material/material_model.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "tests.h"

using namespace IceImpact;
using testing::check;

namespace
{
  const std::string folder = "vtu_series_output";

  std::string
  text_of(const std::string &file)
  {
    std::ifstream      in(folder + "/" + file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  /** The values of attribute @p name in @p text. */
  std::vector<std::string>
  attributes(const std::string &text, const std::string &name)
  {
    std::vector<std::string> values;
    const std::regex         pattern(name + "=\"([^\"]*)\"");
    for (auto m = std::sregex_iterator(text.begin(), text.end(), pattern); m != std::sregex_iterator(); ++m)
      values.push_back((*m)[1]);
    return values;
  }

  struct Snapshot
  {
    std::set<std::string> arrays;
    unsigned int          cells = 0;
  };

  /** The snapshots of series @p name, in the order of its .pvd. */
  std::vector<Snapshot>
  series(const std::string &name)
  {
    std::vector<Snapshot> result;
    for (const std::string &pvtu : attributes(text_of(name + ".pvd"), "file"))
      {
        Snapshot          s;
        const std::string record = text_of(pvtu);
        for (const std::string &array : attributes(record, "Name"))
          s.arrays.insert(array);
        for (const std::string &piece : attributes(record, "Source"))
          for (const std::string &n : attributes(text_of(piece), "NumberOfCells"))
            s.cells += std::stoul(n);
        result.push_back(s);
      }
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  dealii::ParameterHandler                 prm;
  declare_parameters(prm, {"iceberg", "plate"});
  prm.parse_input_from_string(R"(
    set Mode = collision
    subsection Bodies
      set Names = iceberg, plate
      subsection iceberg
        set Shape = sphere
        subsection Shapes
          subsection sphere
            set Radius = 1
            set Element size = 0.15
          end
        end
        subsection Material models
          subsection tsai-wu ice
            subsection Failure
              # The paper's local criterion: elements erode within the run.
              set Nonlocal length = 0
              set Initial failure strain = 0.005
            end
          end
        end
        subsection Boundary conditions
          set Fixed nodes = boundary 1
        end
      end
      subsection plate
        set Shape = block
        set Material model = linear elastic
        subsection Material models
          subsection linear elastic
            set Density = 100000
          end
        end
        subsection Shapes
          subsection block
            set Size = 1.2, 1.2, 0.1
            set Origin = -0.6, -0.6, -1.11
            set Element size = 0.1
          end
        end
        subsection Boundary conditions
          set Initial velocity = 0, 0, 6
        end
      end
    end
    subsection Contact
      set Interfaces = single surface, two surface
      subsection two surface
        set Bodies = plate, iceberg
      end
    end
    subsection Time
      set End time = 0.01
    end
    subsection Output
      set Directory = vtu_series_output
      set Overwrite existing output = true
      set Plots = false
      set VTU interval = 0.004
      set VTU fields = displacement, von_mises
      set VTU bodies = plate
      set Additional VTU series = ice: 0.0025: stress, history: iceberg; whole: 0: all: all
    end
  )");
  Collision::Run run;
  run.parse_parameters(prm);
  std::ostringstream log;
  run.execute(log, MPI_COMM_WORLD);
  MPI_Barrier(MPI_COMM_WORLD);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;

  const auto solution = series("solution"), ice = series("ice"), whole = series("whole");
  check(solution.size() == 4 && ice.size() == 5 && whole.size() == 2,
        "snapshots: solution " + std::to_string(solution.size()) + ", ice " + std::to_string(ice.size()) +
          ", whole " + std::to_string(whole.size()) + " (4, 5 and 2 from the intervals)");
  if (testing::failures() > 0)
    return testing::finish();

  std::set<std::string> ice_arrays = {"sigma_xx", "sigma_yy", "sigma_zz", "sigma_yz", "sigma_xz", "sigma_xy"};
  {
    dealii::ParameterHandler material_prm;
    Material::declare_parameters(material_prm);
    for (const std::string &name : Material::create("tsai-wu ice", material_prm)->history_names())
      ice_arrays.insert(name);
  }
  bool solution_arrays = true, ice_ok = true, plate_cells = true;
  for (const Snapshot &s : solution)
    {
      solution_arrays &= s.arrays == std::set<std::string>{"displacement", "von_mises"};
      plate_cells &= s.cells == 144;
    }
  for (const Snapshot &s : ice)
    ice_ok &= s.arrays == ice_arrays;
  check(solution_arrays, "solution.pvd holds displacement and von_mises only");
  check(plate_cells, "solution.pvd shows the plate's 12 x 12 x 1 = 144 cells only");
  check(ice_ok, "ice.pvd holds the six stresses and the ice model's " +
                  std::to_string(ice_arrays.size() - 6) + " history fields only");
  check(whole[0].arrays.size() > ice_arrays.size() + 2 && whole[0].arrays.count("displacement") &&
          whole[0].arrays.count("mpi_rank"),
        "whole.pvd holds every field (" + std::to_string(whole[0].arrays.size()) + ")");
  check(ice[0].cells + 144 == whole[0].cells && ice.back().cells < ice[0].cells,
        "ice.pvd shows the iceberg's cells: " + std::to_string(ice[0].cells) + " at the start (whole " +
          std::to_string(whole[0].cells) + " minus the plate's 144), " + std::to_string(ice.back().cells) +
          " once some eroded");
  std::filesystem::remove_all(folder);
  return testing::finish();
}
