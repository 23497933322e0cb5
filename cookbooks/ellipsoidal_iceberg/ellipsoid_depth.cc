// Cookbook check: the 'half ellipsoid' shape, loaded from its library by
// the scenario's 'Additional shared libraries' entry, through the whole
// collision set-up. Independent references, semi-axes (1.5, 1, 0.8) m and
// 0.1 m elements:
// - mesh volume = (2/3) π a b c within 1 % (the facets of the surface cut
//   the curved surface by up to about d²/(8 R), R = 0.8 m);
// - the depth below the exposed surface of every element centre is no more
//   than its distance to the pole or to the four rim points on the axes
//   (surface points), and the deepest centre lies within one element size
//   of the smallest semi-axis c (the depth of the back face's centre);
// - the temperature follows the linear profile of the depth exactly.
#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <iostream>

using namespace IceImpact;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  bool       ok   = true;
  const auto check = [&](const bool pass, const std::string &what) {
    if (root)
      std::cout << (pass ? "ok   " : "FAIL ") << what << '\n';
    ok = ok && pass;
  };
  if (argc != 2)
    {
      std::cerr << "usage: ellipsoid_depth LIBRARY.so\n";
      return 2;
    }

  const double a = 1.5, b = 1, c = 0.8, h = 0.1, D = 1.3;
  dealii::ParameterHandler prm;
  read_parameters(prm, std::string("set Additional shared libraries = ") + argv[1] + R"(
    subsection Bodies
      subsection iceberg
        set Shape = half ellipsoid
        subsection Shapes
          subsection half ellipsoid
            set Semi-axes    = 1.5, 1, 0.8
            set Element size = 0.1
          end
        end
        subsection Temperature profile
          set Model               = linear
          set Surface temperature = -1
          set Core temperature    = -16
          set Profile depth       = 1.3
        end
      end
    end
    subsection Contact
      subsection rigid plate
        set Point = 0, 0, -0.8
      end
    end
  )", /*is_file=*/false);
  Collision::Run run;
  run.parse_parameters(prm);
  const auto  solver   = run.make_solver(MPI_COMM_WORLD);
  const auto &cells    = solver->get_element_cells();
  const auto &elements = solver->get_elements();

  double volume = 0, deepest = 0, bound_excess = -1e300, temperature_error = 0;
  const dealii::Point<3> surface[5] = {{0, 0, -c}, {a, 0, 0}, {-a, 0, 0}, {0, b, 0}, {0, -b, 0}};
  for (unsigned int e = 0; e < elements.size(); ++e)
    {
      const auto &state = elements.states[e];
      volume += elements.reference_volume[e];
      deepest = std::max(deepest, state.depth);
      double bound = 1e300;
      for (const auto &q : surface)
        bound = std::min(bound, cells[e]->center().distance(q));
      bound_excess      = std::max(bound_excess, state.depth - bound);
      const double T    = -1. - 15. * std::min(state.depth / D, 1.);
      temperature_error = std::max(temperature_error, std::abs(state.temperature - T));
    }
  volume            = dealii::Utilities::MPI::sum(volume, MPI_COMM_WORLD);
  deepest           = dealii::Utilities::MPI::max(deepest, MPI_COMM_WORLD);
  bound_excess      = dealii::Utilities::MPI::max(bound_excess, MPI_COMM_WORLD);
  temperature_error = dealii::Utilities::MPI::max(temperature_error, MPI_COMM_WORLD);
  const double exact = 2. / 3. * M_PI * a * b * c;
  check(std::abs(volume / exact - 1) <= 0.01,
        "mesh volume " + std::to_string(volume) + " m^3, (2/3) pi a b c = " + std::to_string(exact) +
          " m^3 (" + std::to_string(100 * (volume / exact - 1)) + " %)");
  check(bound_excess <= 1e-9, "every depth is at most the distance to the pole and the rim points");
  check(deepest <= c && deepest >= c - h,
        "deepest element centre at " + std::to_string(deepest) + " m, within h of c = 0.8 m");
  check(temperature_error <= 1e-12, "temperature = linear profile of the depth (-1 -> -16 C over 1.3 m)");
  return ok ? 0 : 1;
}
