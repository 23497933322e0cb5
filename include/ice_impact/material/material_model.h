#pragma once

#include <deal.II/base/array_view.h>
#include <deal.II/base/parameter_handler.h>

#include <ice_impact/material/point_history.h>
#include <ice_impact/material/point_state.h>
#include <ice_impact/utilities/plugin_registry.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Material
  {
    struct ElasticConstants;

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
     *
     * Besides the common PointState, each point has a row of
     * history_names().size() model-specific values (doc/extending.md,
     * "Material history"); the solver stores and moves these rows without
     * knowing what they mean.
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

      /**
       * Lamé's λ, by which a stretch in one direction stresses the others:
       * it couples the stretches of an element whose nodes no neighbour
       * holds, and so lowers that element's stable time step
       * (doc/formulation.md, "Stable time step"). Default: p_wave_modulus(),
       * the limit ν → ½, safe for any isotropic model.
       */
      virtual double
      lame_lambda() const
      {
        return p_wave_modulus();
      }

      /**
       * The model's isotropic elastic constants, if its elasticity is
       * isotropic and linear (an element technology whose stiffnesses are
       * written in them asks for these); null otherwise.
       */
      virtual const ElasticConstants *
      isotropic_elasticity() const
      {
        return nullptr;
      }

      /**
       * Highest temperature [°C] at which the model describes its material:
       * the melting point for ice (0 °C). A temperature profile or a
       * material-point temperature above it is an input error, not a
       * state to extrapolate to. Default: no limit (the model does not
       * depend on temperature).
       */
      virtual double
      maximum_temperature() const
      {
        return std::numeric_limits<double>::infinity();
      }

      /** Rigid materials carry no stress; the solver moves them as a body. */
      virtual bool
      is_rigid() const
      {
        return false;
      }

      /**
       * Names of the model's history values per point, in their order in
       * the point's history row; the number of names is the row's length.
       * They name the VTU cell fields and the material-point CSV columns,
       * so give units in them or in the model's documentation. Default:
       * no history.
       */
      virtual std::vector<std::string>
      history_names() const
      {
        return {};
      }

      /**
       * Position in the history row of a flag (0 or 1) that the model sets
       * when a point releases its stress without plastic strain, as a crack
       * does; the solver then counts the whole stored elastic energy of the
       * element as dissipated (doc/formulation.md, "Energy account").
       * dealii::numbers::invalid_unsigned_int (default) if the model has no
       * such flag.
       */
      virtual unsigned int
      stress_release_flag() const
      {
        return dealii::numbers::invalid_unsigned_int;
      }

      /**
       * Fill the history row @p history of a point whose temperature and
       * depth are set, e.g. with constants that follow from them. Called
       * once per point before the run; the row arrives zeroed. Default:
       * nothing to prepare.
       */
      virtual void
      initialize_point(const PointState &state, double *history) const;

      /**
       * σ_{n+1} for each point from its state, its history row and its
       * strain increment Δε; updates plastic strains and the history. A
       * failed point keeps zero stress.
       */
      virtual void
      update_stresses(const dealii::ArrayView<const SymmetricTensor<2, 3>> &strain_increments,
                      const dealii::ArrayView<PointState> &                 states,
                      const HistoryView &                                   history) const = 0;

      /** Single-point convenience form of update_stresses(). */
      void
      update_stress(const SymmetricTensor<2, 3> &strain_increment,
                    PointState &                 state,
                    double *                     history) const
      {
        // One row: its stride is never used.
        update_stresses(dealii::make_array_view(&strain_increment, &strain_increment + 1),
                        dealii::make_array_view(&state, &state + 1),
                        HistoryView{history, 0});
      }

      /** Yield function value at the current state (0 for elastic models). */
      virtual double
      yield_function(const PointState &state, const double *history) const;

      /**
       * Speed v_c [m/s] at which a tensile crack crosses an element of this
       * material (doc/ice_model.md, "Tensile failure at crack speed"): the
       * solver fades an element whose failure_mode() is tension over
       * h_e / v_c before it erodes. 0 (default): it erodes at once.
       */
      virtual double
      crack_speed() const
      {
        return 0.;
      }

      /**
       * Fracture energy G_f [J/m²] of a crack-band softening of tensile
       * failure (doc/ice_model.md, "Crack band"): an element whose
       * failure_mode() is tension softens its tensile mean stress from
       * tensile_strength() to zero over a volumetric strain 2 G_f / (σ_t
       * h_e) before it erodes. 0 (default): no crack band.
       */
      virtual double
      fracture_energy() const
      {
        return 0.;
      }

      /** σ_t [Pa], the tensile mean stress at which the crack band starts to soften. */
      virtual double
      tensile_strength() const
      {
        return 0.;
      }

      /**
       * h_ref [m] of a size-regularised strain criterion: the solver scales
       * failure_strain_measure() by h_e / h_ref for an element of size h_e
       * before failure_mode() compares it with ε_f (doc/ice_model.md,
       * "Size-regularised strain criterion"). 0 (default): not scaled.
       */
      virtual double
      failure_regularisation_size() const
      {
        return 0.;
      }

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
       * Failure with the tensile test on @p tension_pressure, the element
       * pressure averaged over nonlocal_failure_length() (doc/ice_model.md,
       * "Non-local failure"), and the strain criterion at @p pressure. Default: failure_mode(pressure,
       * strain_measure), for a model whose criterion is local.
       */
      virtual FailureMode
      failure_mode(const double pressure, const double /*tension_pressure*/,
                   const double strain_measure) const
      {
        return failure_mode(pressure, strain_measure);
      }

      /**
       * ℓ [m] over which the solver averages the element pressure for the
       * tensile test of failure_mode() (doc/ice_model.md, "Non-local
       * failure"). 0 (default): each element's own pressure.
       */
      virtual double
      nonlocal_failure_length() const
      {
        return 0.;
      }

      /**
       * Whether the strain criterion, too, reads values averaged over
       * nonlocal_failure_length(): the solver then passes the averaged
       * strain measure and the averaged pressure (for ε_f(p)) to
       * failure_mode() (doc/ice_model.md, "Non-local failure").
       */
      virtual bool
      nonlocal_failure_strain() const
      {
        return false;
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
