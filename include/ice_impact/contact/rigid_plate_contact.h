#pragma once

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/contact/rigid_plate.h>

namespace IceImpact
{
  namespace Contact
  {
    /**
     * Contact of the bodies with an analytic rigid plate in prescribed
     * motion (paper §3.1), registered as "rigid plate": node-to-plate
     * penalty springs with friction, or LS-DYNA's rigid-wall constraint
     * (Method = kinematic). Its force is the load on the struck body; its
     * report adds the penetration and the nominal and actual contact
     * areas (doc/formulation.md).
     */
    class RigidPlateContact : public Interface
    {
    public:
      RigidPlateContact() = default;
      /** A plate set up in code (tests) instead of the parameter file. */
      RigidPlateContact(const RigidPlate &plate, const bool kinematic, const ContactSettings &settings);

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      std::string
      name() const override
      {
        return "rigid plate";
      }

      void
      setup(const SolverView &view, const bool initial) override;

      ContactTotals
      compute_forces(const Step &step, NodalHistory &history, VectorType &force) override;

      ContactTotals
      correct_velocities(const Step &      step,
                         const double      next_step,
                         const double      step_mean,
                         const VectorType &force,
                         VectorType &      velocity,
                         NodalHistory &    history,
                         double &          kinetic_correction) override;

      bool
      reports_load() const override
      {
        return true;
      }

      ContactReport
      report(const double time, const NodalHistory &history, const bool with_areas) const override;

      /** The plate-to-body gap at t = 0 (set by the initial setup()). */
      void
      save_state(std::vector<double> &global, std::vector<double> &local) const override;
      void
      load_state(const std::vector<double> &global, const std::vector<double> &local) override;

      const RigidPlate &
      get_plate() const
      {
        return plate;
      }

    private:
      /** Σ m c / Σ m of the depths c of the nodes behind the plate at @p time (collective). */
      double
      spring_compression(const double time) const;
      /** Section of the undeformed cells by the plane through @p plane_point (collective). */
      double
      nominal_area(const dealii::Point<3> &plane_point) const;
      /** A quarter of each exposed face's plate-projected area per node of it in contact (collective). */
      double
      actual_area(const NodalHistory &history) const;

      RigidPlate plate;
      bool       kinematic = false;
      /** Owned nodes (local index, component 0) that may touch the plate. */
      std::vector<unsigned int> candidates;
      /** Plate to body at t = 0 [m]. */
      double initial_gap = 0;
    };
  } // namespace Contact
} // namespace IceImpact
