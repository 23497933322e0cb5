// The element count that a shape estimates from its parameters, before any
// mesh exists (Geometry::Shape::estimate_elements(), used to refuse a mesh
// too large for the machine up front), against the count of the mesh that
// create_mesh() then builds: equal for the block and the sphere (both
// portions), over element sizes that round up and down; and a block of
// 1e-4 m elements is estimated at the (1.6 / 1e-4)^3 = 4.1e12 it would
// have, without building it.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/geometry/shape.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  std::unique_ptr<Geometry::Shape>
  make_shape(const std::string &name, const std::string &settings)
  {
    dealii::ParameterHandler prm;
    Geometry::ShapeRegistry::declare_plugin_parameters(prm);
    prm.parse_input_from_string("subsection " + name + "\n" + settings + "\nend\n");
    return Geometry::ShapeRegistry::create(name, prm);
  }

  void
  compare(const std::string &name, const std::string &settings, const std::string &what)
  {
    const auto                 shape    = make_shape(name, settings);
    const auto                 estimate = shape->estimate_elements();
    dealii::Triangulation<3> mesh;
    shape->create_mesh(mesh);
    check(estimate.n_elements == mesh.n_active_cells() && estimate.entry == "Element size",
          what + ": estimate " + fmt(estimate.n_elements, 8) + " = " +
            std::to_string(mesh.n_active_cells()) + " cells built");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  compare("block", "set Size = 1.6, 1.6, 1.6\nset Element size = 0.1", "block 1.6 m, h 0.1");
  compare("block", "set Size = 1, 0.5, 0.23\nset Element size = 0.07", "block 1 x 0.5 x 0.23 m, h 0.07");
  compare("block", "set Size = 0.01, 2, 1\nset Element size = 0.3", "block thinner than h");
  compare("sphere", "set Radius = 1\nset Element size = 0.2", "hemisphere R 1, h 0.2");
  compare("sphere", "set Radius = 1\nset Element size = 0.13", "hemisphere R 1, h 0.13");
  compare("sphere", "set Radius = 0.5\nset Element size = 0.1\nset Portion = full sphere",
          "full sphere R 0.5, h 0.1");
  compare("sphere", "set Radius = 2\nset Element size = 1.9", "hemisphere with h near R");

  const auto huge = make_shape("block", "set Size = 1.6, 1.6, 1.6\nset Element size = 1e-4");
  check(huge->estimate_elements().n_elements == std::pow(16000., 3),
        "block 1.6 m, h 1e-4: estimate " + fmt(huge->estimate_elements().n_elements, 3) +
          " = 16000^3, without meshing");
  return testing::finish();
}
