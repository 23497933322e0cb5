// Cost of the solid-shell kernel against the one-point hexahedron kernel
// on the same plate mesh (225 x 225 x 20 mm cells, hull steel): ns per
// element-cycle of compute_solid_shell_forces and compute_internal_forces
// alone (kinematics, material update, hourglass, nodal forces), elastic
// (small velocities) and plastic (every step yields). 'scalar' computes
// both one element at a time (Element/Vectorized kernel = false), the
// reference of the kernels that compute one element per SIMD lane.
//
//   cmake --build build --target solid-shell-benchmark
//   build/bench/solid-shell-benchmark [cells per side] [steps] [scalar]

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/solid_shell_kernel.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

using namespace IceImpact;

namespace
{
  Solver::ElementArrays
  elements_of(const dealii::Triangulation<3> &mesh, const Material::Interface &model,
              const bool shell, const unsigned int points)
  {
    Solver::ElementArrays el;
    el.history_stride = model.history_names().size();
    el.resize(mesh.n_active_cells());
    unsigned int e = 0;
    for (const auto &cell : mesh.active_cell_iterators())
      {
        double X[8][3];
        for (unsigned int I = 0; I < 8; ++I)
          for (unsigned int c = 0; c < 3; ++c)
            X[I][c] = cell->vertex(I)[c];
        std::array<unsigned int, 8> order = {{0, 1, 2, 3, 4, 5, 6, 7}};
        if (shell)
          order = Solver::SolidShell::thickness_order(X);
        for (unsigned int I = 0; I < 8; ++I)
          el.nodes[e][I] = 3 * cell->vertex_index(order[I]);
        el.reference_volume[e] = cell->measure();
        el.density[e]          = model.density();
        if (shell)
          el.add_points(e, points);
        ++e;
      }
    return el;
  }

  double
  ns_per_element_cycle(const bool shell, const double speed, const dealii::Triangulation<3> &mesh,
                       const Material::Interface &model, const unsigned int steps, const bool vectorized)
  {
    Solver::ElementSettings settings;
    settings.vectorized = vectorized;
    Solver::SolidShellSettings shell_settings;
    Solver::ElementArrays      el = elements_of(mesh, model, shell, shell_settings.thickness_points);
    const unsigned int      n  = 3 * mesh.n_vertices();
    std::vector<double>     X(n), u(n, 0.), v(n), f(n);
    for (unsigned int k = 0; k < mesh.n_vertices(); ++k)
      for (unsigned int c = 0; c < 3; ++c)
        {
          X[3 * k + c] = mesh.get_vertices()[k][c];
          // A smooth bending-and-stretching field.
          v[3 * k + c] = speed * std::sin(3.1 * X[3 * k] + 1.7 * X[3 * k + 1] + 40 * X[3 * k + 2] + c);
        }
    const double          dt = 2e-5;
    const Solver::NodalView view{X.data(), u.data(), v.data(), f.data()};
    const auto            start = std::chrono::steady_clock::now();
    for (unsigned int s = 0; s < steps; ++s)
      {
        if (shell)
          Solver::compute_solid_shell_forces(model, settings, shell_settings, dt, view, el, 0, el.size());
        else
          Solver::compute_internal_forces(model, settings, dt, view, el, 0, el.size());
        for (unsigned int i = 0; i < n; ++i)
          u[i] += dt * v[i];
      }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return 1e9 * seconds / (double(steps) * el.size());
  }
} // namespace

int
main(int argc, char **argv)
{
  const unsigned int cells = argc > 1 ? std::atoi(argv[1]) : 64;
  const unsigned int steps = argc > 2 ? std::atoi(argv[2]) : 200;
  const bool         vectorized = !(argc > 3 && std::string(argv[3]) == "scalar");
  dealii::Triangulation<3> mesh;
  dealii::GridGenerator::subdivided_hyper_rectangle(mesh, {cells, cells, 1}, dealii::Point<3>(0, 0, 0),
                                                    dealii::Point<3>(0.225 * cells, 0.225 * cells, 0.02));
  dealii::ParameterHandler prm;
  Material::declare_parameters(prm);
  const auto steel = Material::create("j2 steel", prm);
  std::cout << cells * cells << " elements, " << steps << " steps, "
            << (vectorized ? "one element per SIMD lane" : "one element at a time") << "; ns per element-cycle\n"
            << std::setw(12) << "case" << std::setw(14) << "hexahedron" << std::setw(14)
            << "solid shell" << '\n';
  for (const auto &[name, speed] : {std::pair<const char *, double>{"elastic", 1e-3}, {"plastic", 2.}})
    std::cout << std::setw(12) << name << std::setw(14) << std::setprecision(4)
              << ns_per_element_cycle(false, speed, mesh, *steel, steps, vectorized) << std::setw(14)
              << ns_per_element_cycle(true, speed, mesh, *steel, steps, vectorized) << '\n';
}
