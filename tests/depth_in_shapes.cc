// Depth below the exposed surface and the ice temperature it gives
// (doc/temperature_profiles.md), through the collision set-up:
//
// (a) the sphere shape (R = 1 m, 0.1 m elements, its flat back face held):
//     the depth of an element centre c is R - |c| up to the faceting of the
//     mesh surface: a bilinear facet of diagonal d lies up to d²/(8R) inside
//     the sphere, 3.6 mm for facets of 1.2 h (the cubed-sphere cells near
//     the cube corners are larger than h); the linear profile
//     -1 -> -16 °C over D = 1.3 m then gives T = -1 - 15 min(d/D, 1).
//     The same with 'Portion = full sphere': depth R - |c| from the whole
//     surface, and the mesh volume 4/3 π R³ within 1 %.
// (b) a box meshed in a hand-written Gmsh 2.2 file (the 'mesh file' shape),
//     1.0 x 0.6 x 0.4 m in 10 x 6 x 4 hexahedra, its base (physical tag 7)
//     held: the depth is exactly min(x, 1-x, y, 0.6-y, 0.4-z). The import
//     itself is checked by the element count and the mass ρ V.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>
#include <fstream>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  std::unique_ptr<Solver::ExplicitSolver>
  make_solver(const std::string &iceberg)
  {
    dealii::ParameterHandler prm;
    declare_parameters(prm);
    prm.parse_input_from_string(iceberg + R"(
      subsection Bodies
        subsection iceberg
          subsection Temperature profile
            set Model = linear
            set Surface temperature = -1
            set Core temperature = -16
            set Profile depth = 1.3
          end
        end
      end

      subsection Contact
        subsection rigid plate
          set Point = 0, 0, -5
        end
      end
    )");
    Collision::Run run;
    run.parse_parameters(prm);
    return run.make_solver(MPI_COMM_WORLD);
  }

  // Largest |depth - expected(centre)| and |T - profile(depth)| over the
  // locally owned elements, maximised over the ranks.
  template <typename Expected>
  std::pair<double, double>
  worst_errors(Solver::ExplicitSolver &solver, const Expected &expected)
  {
    double      depth_error = 0, temperature_error = 0;
    const auto &cells = solver.get_element_cells();
    const auto &elements = solver.get_elements();
    for (unsigned int e = 0; e < elements.size(); ++e)
      {
        const auto  &state = elements.states[e];
        const double d     = expected(cells[e]->center());
        depth_error        = std::max(depth_error, std::abs(state.depth - d));
        const double T     = -1. - 15. * std::min(state.depth / 1.3, 1.);
        temperature_error  = std::max(temperature_error, std::abs(state.temperature - T));
      }
    return {dealii::Utilities::MPI::max(depth_error, MPI_COMM_WORLD),
            dealii::Utilities::MPI::max(temperature_error, MPI_COMM_WORLD)};
  }

  // Gmsh 2.2 ASCII mesh of [0,1]x[0,0.6]x[0,0.4] in nx x ny x nz hexahedra,
  // the quadrilaterals of the base z = 0 tagged 7.
  void
  write_box_mesh(const std::string &file, const unsigned int nx, const unsigned int ny,
                 const unsigned int nz)
  {
    const double  L[3] = {1.0, 0.6, 0.4};
    const auto    id   = [&](unsigned i, unsigned j, unsigned k) {
      return 1 + i + (nx + 1) * (j + (ny + 1) * k);
    };
    std::ofstream out(file);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n"
        << (nx + 1) * (ny + 1) * (nz + 1) << '\n';
    for (unsigned int k = 0; k <= nz; ++k)
      for (unsigned int j = 0; j <= ny; ++j)
        for (unsigned int i = 0; i <= nx; ++i)
          out << id(i, j, k) << ' ' << L[0] * i / nx << ' ' << L[1] * j / ny << ' '
              << L[2] * k / nz << '\n';
    out << "$EndNodes\n$Elements\n" << nx * ny + nx * ny * nz << '\n';
    unsigned int n = 0;
    for (unsigned int j = 0; j < ny; ++j)
      for (unsigned int i = 0; i < nx; ++i) // type 3: quadrangle; tags: physical, entity
        out << ++n << " 3 2 7 1 " << id(i, j, 0) << ' ' << id(i, j + 1, 0) << ' '
            << id(i + 1, j + 1, 0) << ' ' << id(i + 1, j, 0) << '\n';
    for (unsigned int k = 0; k < nz; ++k)
      for (unsigned int j = 0; j < ny; ++j)
        for (unsigned int i = 0; i < nx; ++i) // type 5: hexahedron, Gmsh vertex order
          out << ++n << " 5 2 1 1 " << id(i, j, k) << ' ' << id(i + 1, j, k) << ' '
              << id(i + 1, j + 1, k) << ' ' << id(i, j + 1, k) << ' ' << id(i, j, k + 1) << ' '
              << id(i + 1, j, k + 1) << ' ' << id(i + 1, j + 1, k + 1) << ' '
              << id(i, j + 1, k + 1) << '\n';
    out << "$EndElements\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  {
    auto solver = make_solver(R"(
      subsection Bodies
        subsection iceberg
          set Shape = sphere
          subsection Shapes
            subsection sphere
              set Radius = 1
              set Element size = 0.1
            end
          end
        end
      end
)");
    const auto [depth, temperature] =
      worst_errors(*solver, [](const dealii::Point<3> &c) { return 1. - c.norm(); });
    check(depth <= 3.6e-3, "sphere: depth = R - |c| within 3.6 mm (worst " +
                             fmt(depth * 1e3, 2) + " mm)");
    check(temperature <= 1e-12, "sphere: temperature follows the linear profile of the depth");
  }

  {
    auto solver = make_solver(R"(
      subsection Bodies
        subsection iceberg
          set Shape = sphere
          subsection Shapes
            subsection sphere
              set Radius       = 1
              set Element size = 0.1
              set Portion      = full sphere
            end
          end
        end
      end
)");
    const auto [depth, temperature] =
      worst_errors(*solver, [](const dealii::Point<3> &c) { return 1. - c.norm(); });
    check(depth <= 3.6e-3, "full sphere: depth = R - |c| within 3.6 mm, no face held (worst " +
                             fmt(depth * 1e3, 2) + " mm)");
    // The faceted volume lies inside the sphere by about the facets'
    // sagitta h²/(8R) over the surface, 0.3 % here.
    const double volume = solver->total_mass() / 900.;
    check(testing::relatively_close(volume, 4. / 3. * M_PI, 0.01),
          "full sphere: volume " + fmt(volume, 5) + " m^3 = 4/3 pi R^3 within 1 %");
  }

  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      write_box_mesh("box.msh", 10, 6, 4);
    MPI_Barrier(MPI_COMM_WORLD);
    auto solver = make_solver(R"(
      subsection Bodies
        subsection iceberg
          set Shape = mesh file
          set Held boundary ids = 7
          subsection Shapes
            subsection mesh file
              set File = box.msh
            end
          end
        end
      end
)");
    check(solver->n_active_elements() == 240, "mesh file: 240 hexahedra imported");
    check(testing::relatively_close(solver->total_mass(), 900. * 0.24, 1e-12),
          "mesh file: mass = rho V = " + fmt(900. * 0.24, 4) + " kg");
    const auto [depth, temperature] = worst_errors(*solver, [](const dealii::Point<3> &c) {
      return std::min({c[0], 1. - c[0], c[1], 0.6 - c[1], 0.4 - c[2]});
    });
    check(depth <= 1e-12, "mesh file box: depth = distance to the nearest exposed face "
                          "(base held), worst error " + fmt(depth, 2) + " m");
    check(temperature <= 1e-12, "mesh file box: temperature follows the profile");
  }
  return testing::finish();
}
