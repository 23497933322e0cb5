// ice-impact-material: the material-point driver (ice-impact in mode
// "material point", whatever the file's Mode says).
#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return IceImpact::run_command_line(argc, argv, "ice-impact-material", "material point");
}
