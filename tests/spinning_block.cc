// A free elastic block set spinning by 'Boundary conditions/Initial
// velocity function' (doc/formulation.md, "Small spinning fragments"): 3 x
// 3 x 3 hexahedra of 0.15 m about the origin, v = ω × x with ω = 20 rad/s
// about (1, 0, 1)/√2, no supports, no contact, 2 000 steps.
//
// Checks against independent references:
// - the initial kinetic energy is ½ Σ m_i |ω × x_i|², summed here from the
//   lumped masses and reference positions (the parser's field, evaluated by
//   the test itself);
// - the angular momentum Σ m_i x_i × v_i is conserved: central differences
//   with forces that exert no net torque at the configuration they are
//   computed on keep it to round-off (1e-9 relative);
// - the linear momentum stays zero (1e-9 of m |ω| a);
// - the energy balance closes to 1e-5 (a block of three elements across
//   spins stably at the default step; one or two across do not, see the
//   documentation);
// - an expression that does not parse, or two components instead of three,
//   is refused with an error that names 'Initial velocity function'.

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/utilities/input_error.h>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double omega = 20, a = 0.45;

  /** Declare into the fresh @p prm and read the ice and @p expressions. */
  void
  read(dealii::ParameterHandler &prm, const std::string &expressions)
  {
    Material::declare_parameters(prm);
    Solver::BoundaryConditions::declare_parameters(prm);
    prm.parse_input_from_string("subsection Material models\n subsection linear elastic\n"
                                "  set Young's modulus = 9.5e9\n  set Poisson's ratio = 0.3\n"
                                "  set Density = 900\n end\nend\n"
                                "subsection Boundary conditions\n set Initial velocity function = " +
                                expressions + "\nend\n");
  }


  bool
  refused(const std::string &expressions)
  {
    dealii::ParameterHandler   prm;
    Solver::BoundaryConditions bc;
    read(prm, expressions);
    try
      {
        bc.parse_parameters(prm);
      }
    catch (const InputError &error)
      {
        std::cerr << "refused as expected: " << error.what() << std::endl;
        return std::string(error.what()).find("Initial velocity function") != std::string::npos;
      }
    return false;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  // ω = (w, 0, w): ω × x = (-w y, w (x - z), w y).
  const double w = omega / std::sqrt(2.);
  const dealii::Tensor<1, 3> spin({w, 0., w});
  auto mesh = std::make_shared<dealii::Triangulation<3>>();
  dealii::GridGenerator::subdivided_hyper_cube(*mesh, 3, -a / 2, a / 2);
  Solver::Body block;
  block.name = "block";
  block.mesh = mesh;
  std::ostringstream expressions;
  expressions << std::setprecision(17) << -w << "*y; " << w << "*(x - z); " << w << "*y";
  dealii::ParameterHandler prm;
  read(prm, expressions.str());
  block.material = Material::create("linear elastic", prm);
  block.boundary_conditions.parse_parameters(prm);
  Solver::TimeSettings time;
  time.end_time = 1;
  Solver::ExplicitSolver solver(comm, {block}, {}, Solver::ElementSettings(), time);
  solver.setup();

  // Σ over owned nodes of m x × v (positions at the step's start) and of m v.
  const auto momenta = [&](const bool at_reference) {
    const auto &X = solver.get_reference_position();
    const auto &u = solver.get_displacement();
    const auto &v = solver.get_velocity();
    const auto &m = solver.get_mass();
    std::vector<double> local(7, 0.);
    for (unsigned int i = 0; i < v.locally_owned_size(); i += 3)
      {
        dealii::Tensor<1, 3> x, vel;
        for (unsigned int c = 0; c < 3; ++c)
          {
            x[c]   = X.local_element(i + c) + (at_reference ? 0. : u.local_element(i + c));
            vel[c] = v.local_element(i + c);
          }
        const dealii::Tensor<1, 3> L = m.local_element(i) * dealii::cross_product_3d(x, vel);
        const dealii::Tensor<1, 3> rigid = dealii::cross_product_3d(spin, x);
        for (unsigned int c = 0; c < 3; ++c)
          {
            local[c] += L[c];
            local[3 + c] += m.local_element(i) * vel[c];
          }
        local[6] += 0.5 * m.local_element(i) * rigid.norm_square();
      }
    std::vector<double> global(7);
    dealii::Utilities::MPI::sum(local, comm, global);
    return global;
  };

  const std::vector<double> start = momenta(true);
  const double              kinetic = solver.energies().kinetic;
  const double              mass    = solver.total_mass();
  double                    worst_L = 0, worst_p = 0;
  const double              L0 = std::sqrt(start[0] * start[0] + start[1] * start[1] + start[2] * start[2]);
  for (unsigned int s = 0; s < 2000; ++s)
    {
      solver.advance();
      const std::vector<double> now = momenta(false);
      for (unsigned int c = 0; c < 3; ++c)
        {
          worst_L = std::max(worst_L, std::abs(now[c] - start[c]) / L0);
          worst_p = std::max(worst_p, std::abs(now[3 + c]) / (mass * omega * a));
        }
    }
  const double balance = solver.energies().relative_error();
  const bool   bad_syntax = refused("-20*y; 20*(x - ; 0");
  const bool   too_few    = refused("-20*y; 20*x");

  if (root)
    {
      check(testing::relatively_close(kinetic, start[6], 1e-12),
            "initial kinetic energy " + fmt(kinetic, 6) + " J = 1/2 sum m |omega x X|^2");
      check(worst_L < 1e-9, "angular momentum " + fmt(L0, 6) +
                              " kg m^2/s conserved over 2000 steps (to 1e-9)");
      check(worst_p < 1e-9, "linear momentum stays zero (to 1e-9 of m omega a)");
      check(std::abs(balance) < 1e-5, "energy balance closes to 1e-5 at the default step");
      check(bad_syntax, "an expression that does not parse is refused, naming the parameter");
      check(too_few, "two components instead of three are refused, naming the parameter");
    }
  return root ? testing::finish() : 0;
}
