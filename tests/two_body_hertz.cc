// Two-body Hertz contact (doc/formulation.md, "Verification"): an elastic
// body with a paraboloidal cap of radius R = 4 m (E1 = 9.5 GPa, ν1 = 0.3) is
// pressed slowly onto a deformable elastic block of another material
// (E2 = 19 GPa, ν2 = 0.2) through the 'two surface' penalty interface at the
// default 'Penalty scale'; two bodies, each with its own material, in one
// run, at the default safety factor 0.9 and at 0.45 (springs 4x stiffer).
// Reference: Hertz, F = (4/3) E* sqrt(R) δ^{3/2},
// 1/E* = (1 - ν1²)/E1 + (1 - ν2²)/E2, within 5 % over a range of δ. δ is
// the approach of the far faces, D = v t, less the springs' compression
// that the interface reports (spring_compression, F / k; doc/formulation.md,
// "Penalty compliance"). Hertz's δ is the approach of points far away in
// two half-spaces; here the far faces are at H = 1 m from the contact,
// which a half-space would have moved by Boussinesq's
// u_z = F (1 + ν)(3 - 2ν) / (2π E H) each (4-5 % of δ here), so that is
// added to δ. The reported compression is checked on its own against the
// part of the springs' overlap that acts like a uniform gap: the layer
// overlaps the surfaces by c(r) ∝ p(r), and by reciprocity a small gap
// change c(r) shifts the load as a uniform one of its mean weighted with the
// flat-punch pressure 1 / sqrt(a² - r²), which for the Hertzian
// c(r) = c0 sqrt(1 - r²/a²) is c0 / 2. c0 = D - (w1 + w2) from the nodes:
// w1 + w2 are the two bodies' elastic approaches at the centre (each
// relative to its driven or fixed far face). The capped body starts with
// the speed of its driven face, so that no stress wave rings through it.
// Quarter model (symmetry planes x = 0, y = 0) of two 1 x 1 x 1 m bodies
// meshed with hexahedra graded from 7.5 mm at the contact (8 cells across
// the largest contact radius) growing by 1.25 per cell. Also: the interface
// conserves momentum (its forces sum to zero). On 2 ranks.
// Multi-rate time stepping across the contact (doc/formulation.md,
// "Multi-rate time stepping"): the same press with the block 13 times
// heavier than the cap (12 000 kg/m³; Hertz does not depend on the
// density), whose stable step is then 2.5 times the cap's, so that with
// 'Subcycling' on it steps every 2nd step while the contact acts every step
// on both sides. Hertz holds as above, and the forces agree with the
// single-rate run of the same bodies within 1 %. Every run's energy account
// closes within 0.3 % (single rate: < 1e-7; at rate 2: -0.15 %, the
// account's kinetic product over the two-step impulses).

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/explicit_solver.h>

#include <array>
#include <cmath>

#include <ice_impact/geometry/graded_steps.h>
#include "contact_interfaces.h"
#include "elastic_material.h"
#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

namespace
{
  constexpr double H = 1., W = 1., R = 4., a_max = 0.06;

  /**
   * A W x W x H box from z = z0 with cells of size h0 near z = z0 + H
   * (@p fine_at_top) or z0 and near the axis; boundary ids 0-5 as
   * GridGenerator colorizes them (4: bottom, 5: top).
   */
  std::shared_ptr<dealii::Triangulation<3>>
  box(const double z0, const double h0, const bool fine_at_top)
  {
    std::vector<double> x = Geometry::graded_steps(h0, 1.3 * a_max, W);
    std::vector<double> z = Geometry::graded_steps(h0, 1.3 * a_max, H);
    if (fine_at_top)
      std::reverse(z.begin(), z.end());
    auto mesh = std::make_shared<dealii::Triangulation<3>>();
    dealii::GridGenerator::subdivided_hyper_rectangle(*mesh, {x, x, z}, dealii::Point<3>(0, 0, z0),
                                                      dealii::Point<3>(W, W, z0 + H), true);
    for (const auto &cell : mesh->active_cell_iterators())
      cell->set_material_id(0); // colorize numbers cells by octant; one component here
    return mesh;
  }

  /**
   * The two bodies: the block below (of density @p block_density), fixed
   * at its base; the capped body above, driven down at @p speed.
   */
  std::vector<Solver::Body>
  bodies(const double gap, const double speed, const double block_density)
  {
    const double E1 = 9.5e9, nu1 = 0.3, E2 = 19e9, nu2 = 0.2;
    // The cap z = H + gap + r²/(2R) out to r_cap = 5 a_max, then the
    // tangent cone, the rise fading linearly to its flat, driven top.
    std::vector<Solver::Body> bodies(2);
    bodies[0].name = "block";
    // Non-matching meshes (7.5 and 6 mm at the contact), as bodies in
    // contact usually are: no node meets a node of the other body.
    bodies[0].mesh                                = box(0, a_max / 10, true);
    bodies[0].material                            = testing::linear_elastic(E2, nu2, block_density);
    bodies[0].boundary_conditions.fixed           = Solver::NodeSelector("boundary 4", "Fixed nodes");
    bodies[0].boundary_conditions.symmetry_planes = {{0, 0.}, {1, 0.}};
    auto         cap   = box(H + gap, a_max / 8, false);
    const double r_cap = 5 * a_max, top = 2 * H + gap;
    dealii::GridTools::transform(
      [&](const dealii::Point<3> &p) {
        const double r    = std::hypot(p[0], p[1]);
        const double rise = r <= r_cap ? r * r / (2 * R) : r_cap * r_cap / (2 * R) + r_cap * (r - r_cap) / R;
        return dealii::Point<3>(p[0], p[1], p[2] + ((top - p[2]) / H) * rise);
      },
      *cap);
    bodies[1].name      = "cap";
    bodies[1].mesh      = cap;
    bodies[1].material  = testing::linear_elastic(E1, nu1, 900);
    auto &bc            = bodies[1].boundary_conditions;
    bc.driven           = Solver::NodeSelector("boundary 5", "Driven nodes");
    bc.driven_velocity  = dealii::Tensor<1, 3>({0., 0., -speed});
    bc.symmetry_planes  = {{0, 0.}, {1, 0.}};
    bc.initial_velocity = bc.driven_velocity;
    return bodies;
  }

  /** Local index of the owned node at @p z on the axis, -1 if not owned here. */
  int
  axis_node(const dealii::LinearAlgebra::distributed::Vector<double> &X, const double z)
  {
    for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
      if (std::abs(X.local_element(i)) + std::abs(X.local_element(i + 1)) < 1e-12 &&
          std::abs(X.local_element(i + 2) - z) < 1e-9)
        return i + 2;
    return -1;
  }

  /**
   * The load at the step of @p safety_factor, checked against Hertz; the
   * mean forces at the three approaches. With @p subcycling the block must
   * step at rate 2.
   */
  std::array<double, 3>
  press(const MPI_Comm communicator, const double safety_factor, const double block_density, const bool subcycling)
  {
    const double E1 = 9.5e9, nu1 = 0.3, E2 = 19e9, nu2 = 0.2;
    const double E_star    = 1. / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
    const double delta_max = a_max * a_max / R, gap = 1e-5;
    const double load_time = 0.01; // five periods of the lowest mode, 4 H / c_s
    const double speed     = 1.5 * delta_max / load_time;

    dealii::ParameterHandler prm;
    const auto               interfaces = testing::contact_interfaces(R"(
      subsection Contact
        set Interfaces           = two surface
        set Friction coefficient = 0
        subsection two surface
          set Bodies = block, cap
        end
      end
    )",
                                                                     prm);
    Solver::ElementSettings element;
    Solver::TimeSettings    time;
    time.end_time      = load_time;
    time.safety_factor = safety_factor;
    time.subcycling    = subcycling;
    Solver::ExplicitSolver solver(communicator, bodies(gap, speed, block_density), interfaces, element, time);
    solver.setup();
    if (subcycling)
      check(solver.subcycling_description() == "'block' every 2 steps",
            "subcycling: " + solver.subcycling_description());

    // The cap's pole (0, 0, H + gap) and the block's top centre (0, 0, H).
    const auto &X      = solver.get_reference_position();
    const int   pole   = axis_node(X, H + gap);
    const int   centre = axis_node(X, H);
    const auto  global_value = [&](const int i, const dealii::LinearAlgebra::distributed::Vector<double> &v) {
      return dealii::Utilities::MPI::sum(i >= 0 ? v.local_element(i) : 0., communicator);
    };

    // Samples (δ^{3/2}, F, reported compression, c0) in windows of ±5 % of
    // δ_max about 0.5, 0.75 and 1.0 δ_max: the means filter the contact's
    // step-to-step noise.
    const double targets[]  = {0.5, 0.75, 1.0};
    double       sums[3][5] = {}; // Σ δ^{3/2}, Σ F, count, Σ compression, Σ c0
    double       worst_momentum = 0, delta = 0;
    while (!solver.finished() && delta < 1.06 * delta_max)
      {
        solver.advance();
        const auto &u           = solver.get_displacement();
        const double D           = speed * solver.get_time();
        const double compression = solver.interface_report(0).spring_compression;
        // w1: how much less the pole has moved than the driven top; w2: how
        // far the block's top centre has been pushed down.
        const double w1 = D + global_value(pole, u);
        const double w2 = -global_value(centre, u);
        // Force on the block (z < H + gap/2) and the sum over both bodies.
        const auto &f        = solver.get_interface_force(0);
        double      local[2] = {0, 0};
        for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
          {
            local[0] += X.local_element(i + 2) < H + gap / 2 ? f.local_element(i + 2) : 0.;
            local[1] += f.local_element(i + 2);
          }
        const double F          = -4 * dealii::Utilities::MPI::sum(local[0], communicator);
        const double total      = 4 * dealii::Utilities::MPI::sum(local[1], communicator);
        const auto   boussinesq = [&](const double E, const double nu) {
          return F * (1 + nu) * (3 - 2 * nu) / (2 * M_PI * E * H);
        };
        delta = D - compression + boussinesq(E1, nu1) + boussinesq(E2, nu2);
        if (F > 0)
          worst_momentum = std::max(worst_momentum, std::abs(total) / F);
        for (unsigned int k = 0; k < 3; ++k)
          if (std::abs(delta - targets[k] * delta_max) <= 0.05 * delta_max)
            {
              const double sample[5] = {std::pow(delta, 1.5), F, 1, compression, D - (w1 + w2)};
              for (unsigned int j = 0; j < 5; ++j)
                sums[k][j] += sample[j];
            }
      }
    prm.enter_subsection("Contact");
    testing::log() << "safety factor " << safety_factor << ", default penalty scale "
                   << prm.get_double("Penalty scale") << ", block density " << block_density << " kg/m3"
                   << (subcycling ? ", subcycling" : "") << ":\n";
    prm.leave_subsection();
    std::array<double, 3> forces;
    for (unsigned int k = 0; k < 3; ++k)
      {
        const double n       = std::max(sums[k][2], 1.);
        const double d       = std::pow(sums[k][0] / n, 2. / 3.);
        const double F       = sums[k][1] / n;
        forces[k]            = F;
        const double F_hertz = 4. / 3. * E_star * std::sqrt(R) * sums[k][0] / n;
        check(sums[k][2] > 0 && testing::relatively_close(F, F_hertz, 0.05),
              "delta = " + fmt(d * 1e3, 3) + " mm (a = " + fmt(std::sqrt(R * d) * 1e3, 3) +
                " mm, springs " + fmt(sums[k][3] / n * 1e3, 2) + " mm): F = " + fmt(F / 1e3, 3) +
                " kN, Hertz " + fmt(F_hertz / 1e3, 3) + " kN (within 5%)");
        check(testing::relatively_close(sums[k][3], 0.5 * sums[k][4], 0.2),
              "the reported compression is c0/2 from the nodes within 20% (ratio to c0 " +
                fmt(sums[k][3] / sums[k][4], 2) + ")");
      }
    check(worst_momentum < 1e-9, "the interface forces sum to zero (momentum conserved)");
    const double balance = solver.energies().relative_error();
    check(std::abs(balance) <= 3e-3,
          "energy account closes within 0.3 % (" + fmt(std::round(1e4 * balance) / 100, 2) + " %)");
    return forces;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const double safety_factor : {0.9, 0.45})
    press(MPI_COMM_WORLD, safety_factor, 900, false);
  const auto single = press(MPI_COMM_WORLD, 0.9, 12000, false);
  const auto multi  = press(MPI_COMM_WORLD, 0.9, 12000, true);
  for (unsigned int k = 0; k < 3; ++k)
    check(testing::relatively_close(multi[k], single[k], 0.01),
          "subcycled block: F = " + fmt(multi[k] / 1e3, 4) + " kN, single rate " + fmt(single[k] / 1e3, 4) +
            " kN (within 1%)");
  return testing::finish();
}
