#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <ice_impact/contact/exterior_surface.h>
#include <ice_impact/utilities/plugin_registry.h>

#include <memory>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Contact
  {
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * Settings shared by every contact interface (subsection "Contact"):
     * penalty stiffness and friction, as LS-DYNA's *CONTACT cards set them
     * per interface from common defaults.
     */
    struct ContactSettings
    {
      /** s in k = s m / Δt² (LS-DYNA SOFT=1 style), 0 < s <= 0.5. */
      double penalty_scale        = 0.1;
      /** Coulomb coefficient, static = dynamic (paper §3.1: 0.15). */
      double friction_coefficient = 0.15;
      /**
       * ξ: viscous damping of the penalty springs as a fraction of critical
       * (LS-DYNA's VDC = 100 ξ), 0 <= ξ <= 1.
       */
      double damping = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /**
       * Declare, in an interface's own subsection, the entries that
       * override the shared ones for that interface (empty: the shared
       * value), as LS-DYNA's *CONTACT cards.
       */
      static void
      declare_overrides(dealii::ParameterHandler &prm);
      /** These settings with the overrides of the current (interface) subsection. */
      ContactSettings
      overridden(dealii::ParameterHandler &prm) const;

    private:
      /** The ranges, naming the entry of the current subsection. */
      void
      check() const;
    };

    /**
     * What the solver shows a contact interface: the mesh and the nodal
     * vectors (ghosted, in the solver's DoF numbering; a node's three
     * components are adjacent). Valid from one Interface::setup() call to
     * the next: the solver calls setup() again after every removal of
     * eroded elements, when DoFs and vectors have been rebuilt.
     */
    struct SolverView
    {
      MPI_Comm                     communicator;
      const dealii::DoFHandler<3> *dof_handler;
      /**
       * Whether each active cell (by active cell index; owned and ghost
       * cells) carries an element; the others have eroded.
       */
      const std::vector<char> *    has_element;
      const VectorType *           reference_position;
      const VectorType *           displacement; ///< u^{n+1} when forces are computed
      const VectorType *           velocity;     ///< v^{n+½}
      const VectorType *           mass;         ///< lumped nodal mass
      /** Owned node indices (local, component 0) of the active cells. */
      const std::vector<unsigned int> *nodes;
      /** The exterior surface of the active cells (rebuilt after erosion). */
      const ExteriorSurface *surface;
      /** Size of the bodies, for tolerances [m]. */
      double                       length_scale;
      /** Velocity of the driven layer that carries the body (0 if none). */
      dealii::Tensor<1, 3>         body_velocity;
      /** Names of the bodies ('Bodies/Names'); surface body tags index this list. */
      std::vector<std::string> body_names;
      /** Whether each body is rigid (prescribed motion). */
      std::vector<bool> body_is_rigid;
    };

    /** The step for which forces are computed: t^{n+1}, Δt^{n+½}. */
    struct Step
    {
      double time      = 0;
      double time_step = 0;
    };

    /** What one contact sweep adds up on this rank. */
    struct ContactTotals
    {
      dealii::Tensor<1, 3> force;        ///< on the struck body, sum over nodes
      double               contact_work = 0; ///< stored + dissipated in the interface, this step
      double               plate_work   = 0; ///< external work of a moving rigid partner, this step
      unsigned int         n_contact_nodes = 0;
    };

    /**
     * What the solver keeps of an interface per node and carries with the
     * nodes through erosion and repartition: the interface's nodal forces
     * of the last step and three values of its own per node (e.g. a
     * penetration offset), in the solver's numbering.
     */
    struct NodalHistory
    {
      VectorType force;
      VectorType state;
    };

    /** Load on the struck body and its contact areas (collective, all ranks). */
    struct ContactReport
    {
      dealii::Tensor<1, 3> force;            ///< on the body [N]
      double               normal_force = 0; ///< force·n [N]
      double               penetration  = 0; ///< approach since first touch [m]
      double               nominal_area = 0; ///< undeformed body ∩ struck plane [m²]
      double               actual_area  = 0; ///< tributary area of nodes in contact [m²]
      /**
       * Mean compression of the penalty springs in contact, F / k: the
       * mass-weighted mean depth of the nodes behind the surface they
       * touch (k ∝ m), zero for constraint methods [m]. Subtracted from an
       * approach it gives the bodies' own (doc/formulation.md,
       * "Penalty compliance").
       */
      double               spring_compression = 0;
      unsigned int         n_contact_nodes = 0;
    };

    /**
     * A contact interface: a plugin (see PluginRegistry) chosen by name in
     * 'Contact/Interfaces'; several may act in one run. Each keeps its own
     * nodal contact forces (a vector the solver owns and carries through
     * erosion, so that the trapezoidal work of the forces is exact), and
     * books its own energy: the work of its forces on the bodies,
     * −½ (f^n + f^{n+1})·Δu, is what the interface stores (penalty springs)
     * and dissipates (friction), less the work of a moving rigid partner.
     *
     * All interfaces are eroding: setup() is called again after every
     * removal of failed elements, and rebuilds the exterior surface from
     * the cells that are still active.
     */
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /** Read 'Contact/<name>' (the current subsection) and the shared settings. */
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /** Name for CSV columns and messages. */
      virtual std::string
      name() const = 0;

      /**
       * Build surfaces, node lists and search structures from @p view;
       * at t = 0 (@p initial) also check the start configuration.
       */
      virtual void
      setup(const SolverView &view, const bool initial) = 0;

      /**
       * Penalty forces at u^{n+1}: write this interface's new nodal forces
       * into the owned entries of @p history.force (which hold the previous
       * step's on entry) and add them to the owned entries of @p force.
       */
      virtual ContactTotals
      compute_forces(const Step &step, NodalHistory &history, VectorType &force) = 0;

      /**
       * Constraint (kinematic) methods act on the velocity after the free
       * update v^{n+3/2} = v^{n+½} + Δt M⁻¹ f instead; @p next_step is
       * Δt^{n+3/2}, @p step_mean the mean of both steps. Adds Σ ½ m v_old·Δv
       * to @p kinetic_correction. Penalty methods do nothing here.
       */
      virtual ContactTotals
      correct_velocities(const Step & /*step*/,
                         const double /*next_step*/,
                         const double /*step_mean*/,
                         const VectorType & /*force*/,
                         VectorType & /*velocity*/,
                         NodalHistory & /*history*/,
                         double & /*kinetic_correction*/)
      {
        return {};
      }

      /**
       * For a checkpoint: the scalars this interface keeps beyond its
       * NodalHistory and what setup() rebuilds, split into @p global values
       * (the same on every rank) and @p local ones (this rank's share of a
       * sum, e.g. dissipated work). Collective.
       */
      virtual void
      save_state(std::vector<double> & /*global*/, std::vector<double> & /*local*/) const
      {}

      /**
       * Set what save_state() returned, after setup(view, false) on resume.
       * @p local is this rank's row when the rank count is unchanged, else
       * the sums on rank 0 and zeros elsewhere.
       */
      virtual void
      load_state(const std::vector<double> & /*global*/, const std::vector<double> & /*local*/)
      {}

      /** Whether this interface's force is the load on the struck body (the plate). */
      virtual bool
      reports_load() const
      {
        return false;
      }

      /**
       * Load, penetration and areas at time @p time from this interface's
       * forces (collective); interfaces without a struck plane report their
       * force and contact node count only.
       */
      virtual ContactReport
      report(const double time, const NodalHistory &history, const bool with_areas) const;

    protected:
      /** Set by create(): the shared settings of subsection "Contact". */
      ContactSettings settings;
      /** Whatever setup() was last given. */
      SolverView      view{};

      friend std::vector<std::unique_ptr<Interface>>
      create_interfaces(dealii::ParameterHandler &prm);
    };

    using Registry = PluginRegistry<Interface>;

    /** Declare subsection "Contact": the interface list, shared settings, every plugin. */
    void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Create the interfaces named in 'Contact/Interfaces', in that order. */
    std::vector<std::unique_ptr<Interface>>
    create_interfaces(dealii::ParameterHandler &prm);

    /** Sum of @p interface_force over @p nodes (owned, component 0) on all ranks. */
    ContactReport
    sum_nodal_forces(const MPI_Comm                    communicator,
                     const std::vector<unsigned int> &nodes,
                     const VectorType &               interface_force);
  } // namespace Contact
} // namespace IceImpact

/** Register a contact interface; use once in the interface's .cc file. */
#define ICE_IMPACT_REGISTER_CONTACT_INTERFACE(Class, name, description) \
  ICE_IMPACT_REGISTER_PLUGIN(::IceImpact::Contact::Interface, Class, name, description)
