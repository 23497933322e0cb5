#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>

#include <ice_impact/contact/rigid_plate_contact.h>
#include <ice_impact/geometry/plane_section.h>
#include <ice_impact/utilities/input_error.h>

#include <limits>
#include <sstream>

namespace IceImpact
{
  namespace Contact
  {
    using namespace dealii;

    RigidPlateContact::RigidPlateContact(const RigidPlate &     plate,
                                         const bool             kinematic,
                                         const ContactSettings &settings)
      : plate(plate)
      , kinematic(kinematic)
    {
      this->settings = settings;
    }


    void
    RigidPlateContact::declare_parameters(ParameterHandler &prm)
    {
      RigidPlate::declare_parameters(prm);
      prm.declare_entry("Method", "penalty", Patterns::Selection("penalty|kinematic"),
                        "'penalty': node-to-plate penalty springs k = s m / dt^2 "
                        "(doc/formulation.md). 'kinematic': the constraint method of "
                        "LS-DYNA's rigid walls -- penetrating nodes are put back on the "
                        "plate through their velocity; no penetration, no penalty "
                        "compliance (accurate contact stiffness, e.g. for Hertz), but "
                        "impacts are perfectly plastic.");
    }


    void
    RigidPlateContact::parse_parameters(ParameterHandler &prm)
    {
      plate.parse_parameters(prm);
      kinematic = prm.get("Method") == "kinematic";
    }


    void
    RigidPlateContact::setup(const SolverView &new_view, const bool initial)
    {
      view       = new_view;
      candidates = *view.nodes;
      if (!initial)
        return;
      double gap = std::numeric_limits<double>::infinity();
      for (const unsigned int i : candidates)
        {
          Point<3> x;
          for (unsigned int c = 0; c < 3; ++c)
            x[c] = view.reference_position->local_element(i + c);
          gap = std::min(gap, plate.gap(x, 0.));
        }
      initial_gap = Utilities::MPI::min(gap, view.communicator);
      if (initial_gap < -1e-9 * view.length_scale)
        {
          std::ostringstream depth;
          depth << -initial_gap;
          throw InputError("Contact/rigid plate/Point",
                           "the plate starts inside the body (it is " + depth.str() +
                             " m deep in it); place it outside");
        }
    }


    void
    RigidPlateContact::save_state(std::vector<double> &global, std::vector<double> &) const
    {
      global = {initial_gap};
    }


    void
    RigidPlateContact::load_state(const std::vector<double> &global, const std::vector<double> &)
    {
      AssertThrow(global.size() == 1, ExcMessage("the checkpoint holds no rigid plate state"));
      initial_gap = global[0];
    }


    ContactTotals
    RigidPlateContact::compute_forces(const Step &step, NodalHistory &history, VectorType &force)
    {
      if (kinematic)
        return {};
      return compute_plate_contact(plate, settings, step.time, step.time_step, candidates,
                                   view.reference_position->begin(), view.displacement->begin(),
                                   view.velocity->begin(), view.mass->begin(),
                                   history.force.begin(), force.begin());
    }


    ContactTotals
    RigidPlateContact::correct_velocities(const Step &      step,
                                          const double      next_step,
                                          const double      step_mean,
                                          const VectorType &force,
                                          VectorType &      velocity,
                                          NodalHistory &    history,
                                          double &          kinetic_correction)
    {
      if (!kinematic)
        return {};
      return apply_kinematic_plate_contact(plate, settings, step.time, next_step, step_mean,
                                           step.time_step, candidates,
                                           view.reference_position->begin(),
                                           view.displacement->begin(), view.mass->begin(),
                                           force.begin(), velocity.begin(),
                                           history.force.begin(), kinetic_correction);
    }


    ContactReport
    RigidPlateContact::report(const double      time,
                              const NodalHistory &history,
                              const bool        with_areas) const
    {
      ContactReport report = sum_nodal_forces(view.communicator, candidates, history.force);
      report.normal_force  = report.force * plate.normal;

      // Penetration: the approach of the body, i.e. how far the plate has
      // advanced into the undeformed body (which itself moves with the
      // driven layer) less the mean compression of the penalty springs,
      // F / k of the nodes in contact: Σ k_i c_i / Σ k_i with c_i = -g_i the
      // depth of node i behind the plate surface and k_i ∝ m_i
      // (doc/formulation.md, "Contact with an analytic rigid plate"). For
      // kinematic contact the depths are zero to round-off.
      const Tensor<1, 3> body_shift = time * view.body_velocity;
      const double       advance =
        time * (plate.velocity * plate.normal) - body_shift * plate.normal - initial_gap;
      const double compression = spring_compression(time);
      report.penetration       = std::max(0., advance - compression);
      report.spring_compression = compression;
      if (!with_areas)
        return report;

      // Nominal area: section of the undeformed bodies (eroded cells
      // included) by the plate plane at the (net) penetration, both in the
      // body's frame.
      report.nominal_area = nominal_area(plate.point(time) - body_shift -
                                         (advance - std::max(0., advance - compression)) * plate.normal);
      report.actual_area  = actual_area(history);
      return report;
    }


    double
    RigidPlateContact::spring_compression(const double time) const
    {
      const Point<3> p          = plate.point(time);
      double         moments[2] = {0, 0}; // Σ m c, Σ m
      for (const unsigned int i : candidates)
        {
          Point<3> x;
          for (unsigned int c = 0; c < 3; ++c)
            x[c] = view.reference_position->local_element(i + c) + view.displacement->local_element(i + c);
          const double g = (x - p) * plate.normal;
          if (g < 0 && plate.covers(x, time))
            {
              moments[0] -= view.mass->local_element(i) * g;
              moments[1] += view.mass->local_element(i);
            }
        }
      Utilities::MPI::sum(moments, view.communicator, moments);
      return moments[1] > 0 ? moments[0] / moments[1] : 0.;
    }


    double
    RigidPlateContact::nominal_area(const Point<3> &plane_point) const
    {
      double nominal = 0;
      for (const auto &cell : view.dof_handler->active_cell_iterators())
        if (cell->is_locally_owned())
          {
            std::array<Point<3>, 8> v;
            for (unsigned int I = 0; I < 8; ++I)
              v[I] = cell->vertex(I);
            nominal += Geometry::hexahedron_section_area(v, plane_point, plate.normal);
          }
      return Utilities::MPI::sum(nominal, view.communicator);
    }


    double
    RigidPlateContact::actual_area(const NodalHistory &history) const
    {
      // A face is exposed at the boundary or next to an eroded cell.
      VectorType status(history.force);
      status.update_ghost_values();
      const auto &                         partitioner = *status.get_partitioner();
      std::vector<types::global_dof_index> dofs(24);
      double                               actual = 0;
      for (const auto &cell : view.dof_handler->active_cell_iterators())
        {
          if (!cell->is_locally_owned() || !(*view.has_element)[cell->active_cell_index()])
            continue;
          cell->get_dof_indices(dofs);
          for (const unsigned int f : GeometryInfo<3>::face_indices())
            {
              const bool exposed = cell->face(f)->at_boundary() ||
                                   !(*view.has_element)[cell->neighbor(f)->active_cell_index()];
              if (!exposed)
                continue;
              Point<3>     x[4];
              unsigned int n_touching = 0;
              for (unsigned int k = 0; k < 4; ++k)
                {
                  const unsigned int i =
                    partitioner.global_to_local(dofs[3 * GeometryInfo<3>::face_to_cell_vertices(f, k)]);
                  Tensor<1, 3> fc;
                  for (unsigned int c = 0; c < 3; ++c)
                    {
                      x[k][c] = view.reference_position->local_element(i + c) +
                                view.displacement->local_element(i + c);
                      fc[c] = status.local_element(i + c);
                    }
                  n_touching += fc.norm_square() > 0;
                }
              if (n_touching == 0)
                continue;
              const double area = 0.5 * std::abs(cross_product_3d(x[3] - x[0], x[2] - x[1]) * plate.normal);
              actual += 0.25 * area * n_touching;
            }
        }
      return Utilities::MPI::sum(actual, view.communicator);
    }
  } // namespace Contact
} // namespace IceImpact

ICE_IMPACT_REGISTER_CONTACT_INTERFACE(IceImpact::Contact::RigidPlateContact, "rigid plate",
                                      "an analytic rigid plate in prescribed motion (paper "
                                      "§3.1), penalty or kinematic; parameters in 'Contact/"
                                      "rigid plate'.")
