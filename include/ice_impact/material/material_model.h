#pragma once

#include <deal.II/base/array_view.h>
#include <deal.II/base/parameter_handler.h>

#include <ice_impact/material/point_state.h>
#include <ice_impact/utilities/plugin_registry.h>

#include <memory>
#include <string>

namespace IceImpact
{
  namespace Material
  {
    /**
     * A constitutive model at the material-point level: no mesh, no
     * solver. Models are plugins (see PluginRegistry) chosen by name; each
     * reads its parameters from subsection "Material models/<name>".
     *
     * The stress update works on batches of points so that the solver pays
     * one virtual call per batch and the model's loop can be inlined.
     * Strain increments are small-strain increments in the frame in which
     * the stress is stored (the solver rotates the stress objectively
     * first, see kinematics/objective_rotation.h).
     */
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /** Read the parameters; called inside the model's own subsection. */
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      virtual double
      density() const = 0;

      /**
       * λ + 2G, which sets the dilatational wave speed and so the stable
       * time step; 0 for a rigid material.
       */
      virtual double
      p_wave_modulus() const = 0;

      /** Rigid materials carry no stress; the solver moves them as a body. */
      virtual bool
      is_rigid() const
      {
        return false;
      }

      /**
       * Prepare a point whose temperature and depth are set: fill
       * PointState::point_constants. Called once per point before the run.
       */
      virtual void
      initialize_point(PointState &state) const;

      /**
       * σ_{n+1} for each point from its state and strain increment Δε;
       * updates plastic strains. A failed point keeps zero stress.
       */
      virtual void
      update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &strain_increments,
                      const dealii::ArrayView<PointState> &                 states) const = 0;

      /** Single-point convenience form of update_stresses(). */
      void
      update_stress(const SymmetricTensor<2, 3> &strain_increment, PointState &state) const
      {
        update_stresses(dealii::make_array_view(&strain_increment, &strain_increment + 1),
                        dealii::make_array_view(&state, &state + 1));
      }

      /** Yield function value at the current state (0 for elastic models). */
      virtual double
      yield_function(const PointState &state) const;

      /** The strain measure that the failure criterion uses. */
      virtual double
      failure_strain_measure(const PointState &state) const
      {
        return state.equivalent_plastic_strain;
      }

      /**
       * Failure of an element from its mean pressure and mean failure strain
       * measure (or from one point's values, see evaluates_failure_at_mean()).
       */
      virtual FailureMode
      failure_mode(const double /*pressure*/, const double /*strain_measure*/) const
      {
        return FailureMode::none;
      }

      /**
       * True (default) if failure is judged on the element means of p and
       * the strain measure; false if any single point meeting the criterion
       * fails the element.
       */
      virtual bool
      evaluates_failure_at_mean() const
      {
        return true;
      }

      /** Elastic strain energy per unit volume of @p stress. */
      virtual double
      strain_energy_density(const SymmetricTensor<2, 3> &stress) const = 0;
    };

    using Registry = PluginRegistry<Interface>;

    /** Declare subsection "Material models" with every model's parameters. */
    void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Create model @p name from subsection "Material models/<name>". */
    std::unique_ptr<Interface>
    create(const std::string &name, dealii::ParameterHandler &prm);
  } // namespace Material
} // namespace IceImpact

/** Register a material model; use once in the model's .cc file. */
#define ICE_IMPACT_REGISTER_MATERIAL_MODEL(Class, name, description) \
  ICE_IMPACT_REGISTER_PLUGIN(::IceImpact::Material::Interface, Class, name, description)
