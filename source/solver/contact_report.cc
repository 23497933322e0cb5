#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>

#include <ice_impact/geometry/plane_section.h>
#include <ice_impact/solver/explicit_solver.h>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    ContactReport
    ExplicitSolver::contact_report(const bool with_areas) const
    {
      ContactReport report;
      if (!plate.enabled)
        return report;

      Tensor<1, 3> local_force;
      for (const unsigned int i : contact_candidates)
        for (unsigned int c = 0; c < 3; ++c)
          local_force[c] += contact_force.local_element(i + c);
      for (unsigned int c = 0; c < 3; ++c)
        report.force[c] = Utilities::MPI::sum(local_force[c], communicator);
      report.normal_force = report.force * plate.normal;

      // Penetration: how far the plate has advanced into the undeformed
      // body, which itself moves with the driven layer.
      const Tensor<1, 3> body_shift = current_time * bc.driven_velocity * (bc.driven.empty() ? 0. : 1.);
      report.penetration =
        std::max(0., current_time * (plate.velocity * plate.normal) - body_shift * plate.normal -
                       initial_gap);

      unsigned int n_contact = 0;
      for (const unsigned int i : contact_candidates)
        n_contact += (contact_force.local_element(i) != 0 || contact_force.local_element(i + 1) != 0 ||
                      contact_force.local_element(i + 2) != 0);
      report.n_contact_nodes = Utilities::MPI::sum(n_contact, communicator);
      if (!with_areas)
        return report;

      // Nominal area: section of the undeformed body (eroded cells
      // included) by the plate plane, both in the body's frame.
      const Point<3> plane_point = plate.point(current_time) - body_shift;
      double         nominal     = 0;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            std::array<Point<3>, 8> v;
            for (unsigned int I = 0; I < 8; ++I)
              v[I] = cell->vertex(I);
            nominal += Geometry::hexahedron_section_area(v, plane_point, plate.normal);
          }
      report.nominal_area = Utilities::MPI::sum(nominal, communicator);

      // Actual area: a quarter of the plate-projected area of each exposed
      // face (at the boundary or next to an eroded cell) goes to each of its
      // nodes that is in contact.
      VectorType status(contact_force);
      status.update_ghost_values();
      double actual = 0;
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          if (elements.states[e].failed)
            continue;
          const auto &cell = element_cells[e];
          for (const unsigned int f : GeometryInfo<3>::face_indices())
            {
              const bool exposed = cell->face(f)->at_boundary() ||
                                   cell->neighbor(f)->active_fe_index() != 0;
              if (!exposed)
                continue;
              Point<3>     x[4];
              bool         touching[4];
              unsigned int n_touching = 0;
              for (unsigned int k = 0; k < 4; ++k)
                {
                  const unsigned int i = elements.nodes[e][GeometryInfo<3>::face_to_cell_vertices(f, k)];
                  Tensor<1, 3>       fc;
                  for (unsigned int c = 0; c < 3; ++c)
                    {
                      x[k][c] = reference_position.local_element(i + c) +
                                displacement.local_element(i + c);
                      fc[c] = status.local_element(i + c);
                    }
                  touching[k] = fc.norm_square() > 0;
                  n_touching += touching[k];
                }
              if (n_touching == 0)
                continue;
              const double area =
                0.5 * std::abs(cross_product_3d(x[3] - x[0], x[2] - x[1]) * plate.normal);
              actual += 0.25 * area * n_touching;
            }
        }
      report.actual_area = Utilities::MPI::sum(actual, communicator);
      return report;
    }
  } // namespace Solver
} // namespace IceImpact
