#pragma once

#include <deal.II/lac/la_parallel_vector.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/contact/exterior_surface.h>
#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/body.h>
#include <ice_impact/solver/contact_interfaces.h>
#include <ice_impact/solver/distributed_mesh.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/element_sets.h>
#include <ice_impact/solver/energy_account.h>
#include <ice_impact/solver/erosion_ledger.h>
#include <ice_impact/solver/instability_error.h>
#include <ice_impact/solver/nodal_loads.h>
#include <ice_impact/solver/nodal_state.h>
#include <ice_impact/solver/node_sets.h>
#include <ice_impact/solver/nonlocal_average.h>
#include <ice_impact/solver/selective_mass_scaling.h>
#include <ice_impact/solver/solver_reports.h>
#include <ice_impact/solver/subcycling.h>
#include <ice_impact/solver/time_settings.h>
#include <ice_impact/temperature/temperature_profile.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    using Contact::ContactReport;

    /**
     * The explicit dynamics solver (doc/formulation.md): one DoFHandler with
     * hp::FECollection {FE_Q(1)^3, FE_Nothing^3} on a fully distributed
     * triangulation,
     * lumped mass, central differences (Newmark β = 0, γ = ½), element
     * technologies chosen per body (element_technology.h), contact
     * interfaces (contact/contact_interface.h: rigid plate, single- and
     * two-surface), kinematic boundary conditions, and erosion by switching
     * failed cells to FE_Nothing.
     *
     * The time loop never allocates or re-initialises FEValues: element
     * connectivity and reference data are built once (and again only after
     * erosion), and the kernel works on the vectors' local storage.
     *
     * The solver coordinates its parts (doc/extending.md, "The solver's
     * parts"): DistributedMesh, NodalState, ElementSets, NodalLoads,
     * EnergyAccount, ErosionLedger and the cell record.
     */
    class ExplicitSolver
    {
    public:
      /**
       * @p bodies: at least one, each with its own mesh, material and
       * boundary conditions; one deformable body at least.
       */
      ExplicitSolver(const MPI_Comm                                   communicator,
                     std::vector<Body>                                bodies,
                     std::vector<std::shared_ptr<Contact::Interface>> contact_interfaces,
                     const ElementSettings &                          element_settings,
                     const TimeSettings &                             time_settings);
      ~ExplicitSolver();

      /** Build mesh, DoFs, elements, masses, temperatures, initial state. */
      void
      setup();

      /**
       * Instead of setup(): continue from the checkpoint in @p directory
       * (written by save_checkpoint(), on any number of ranks). Returns the
       * caller's text stored with it.
       */
      std::string
      resume(const std::string &directory);

      /**
       * Write the state into the existing, empty @p directory (collective):
       * each cell's erosion flag, element record and nodal values, in
       * the order of the partition, and a text file of the scalars and the partition
       * with @p caller_state (solver/checkpoint.h).
       */
      void
      save_checkpoint(const std::string &directory, const std::string &caller_state);

      /** Advance one step; throws InstabilityError on NaN or inverted cells. */
      void
      advance();

      /**
       * Throw an InstabilityError if |@p e.relative_error()| exceeds
       * 'Time/Energy error limit' (collective; @p e from energies()).
       */
      void
      check_energy_balance(const EnergyBalance &e) const;

      bool
      finished() const
      {
        return current_time >= time.end_time * (1 - 1e-12) || erosion.whole_body_eroded();
      }

      /** Whether every deformable element has failed: the run then ends early. */
      bool
      whole_body_eroded() const
      {
        return erosion.whole_body_eroded();
      }

      double
      get_time() const
      {
        return current_time;
      }
      double
      get_time_step() const
      {
        return dt;
      }
      unsigned int
      get_step() const
      {
        return step_number;
      }

      /** Global energy account (collective). */
      EnergyBalance
      energies() const;

      /** Energy held and lost by each component, in the order of get_parts() (collective). */
      std::vector<PartEnergy>
      part_energies() const;

      /** Mass, momentum and kinetic energy of each body, in the order of get_bodies() (collective). */
      std::vector<BodyMotion>
      body_motions() const;

      /** Mean motion of every body's probes, bodies in order (collective). */
      std::vector<ProbeMotion>
      probe_motions() const;

      /** The bodies, in the order of 'Bodies/Names'. */
      const std::vector<Body> &
      get_bodies() const
      {
        return bodies;
      }
      /** The components of all bodies; a cell's material id indexes this list. */
      const std::vector<Part> &
      get_parts() const
      {
        return parts;
      }

      /** The non-local average of the failure measures: its passes per body (doc/ice_model.md, "Non-local failure"). */
      const NonlocalAverage &
      get_nonlocal_average() const
      {
        return nonlocal_average;
      }

      /** Reaction force of the driven layer on the body [N] (collective). */
      dealii::Tensor<1, 3>
      driven_reaction() const;

      /**
       * Load on the struck body from the interface that reports it (the
       * rigid plate): force, penetration and (if @p with_areas) the nominal
       * and actual contact areas (collective). Empty without such an
       * interface.
       */
      ContactReport
      contact_report(const bool with_areas = true) const;

      /** The contact interfaces, in the order of 'Contact/Interfaces'. */
      const std::vector<std::shared_ptr<Contact::Interface>> &
      get_contact_interfaces() const
      {
        return contacts.list();
      }

      /** Energy stored and dissipated in each interface so far (collective). */
      std::vector<double>
      interface_energies() const;

      /** Nodal forces of interface @p k in the last step (owned entries). */
      const VectorType &
      get_interface_force(const unsigned int k) const
      {
        return contacts.force(k);
      }

      /** Report of interface @p k (collective). */
      ContactReport
      interface_report(const unsigned int k, const bool with_areas = false) const;

      /** Number of eroded elements so far (global). */
      unsigned int
      n_eroded() const
      {
        return erosion.n_eroded();
      }

      /** Elements failed so far by the tensile cut-off (collective). */
      unsigned int
      n_failed_in_tension() const;

      /** Elements failed so far as parts of small fragments ('Erosion/Fragment size limit'). */
      unsigned int
      n_fragment_elements_failed() const
      {
        return erosion.n_fragment_elements_failed();
      }

      /** "'part' every r steps" for the subcycled components, or empty (Time/Subcycling). */
      std::string
      subcycling_description() const
      {
        std::vector<std::string> names;
        for (const Part &p : parts)
          names.push_back(p.name);
        return subcycling.describe(names);
      }

      /** Global counts (collective). */
      unsigned int
      n_active_elements() const;
      double
      total_mass() const;
      /**
       * Mass that selective mass scaling adds to the thickness modes of the
       * solid-shell elements: Σ_e 8 β_e, the increase of the mass matrix's
       * diagonal per direction (the translational mass total_mass() does
       * not change; collective).
       */
      double
      added_mass() const;
      /**
       * Mass of the elements whose technology takes part in selective mass
       * scaling (ElementTechnology::has_thickness_modes(); collective).
       */
      double
      shell_mass() const;
      /** Mass of the failed elements so far (collective). */
      double
      eroded_mass() const;

      // Access for tests and postprocessing.
      const dealii::DoFHandler<3> &
      get_dof_handler() const
      {
        return mesh.dof_handler;
      }
      const VectorType &
      get_displacement() const
      {
        return nodal.displacement;
      }
      const VectorType &
      get_velocity() const
      {
        return nodal.velocity;
      }
      const VectorType &
      get_mass() const
      {
        return nodal.mass;
      }
      const VectorType &
      get_reference_position() const
      {
        return nodal.reference_position;
      }
      ElementArrays &
      get_elements()
      {
        return elements;
      }
      const ElementArrays &
      get_elements() const
      {
        return elements;
      }
      const std::vector<typename dealii::DoFHandler<3>::active_cell_iterator> &
      get_element_cells() const
      {
        return element_cells;
      }
      MPI_Comm
      get_communicator() const
      {
        return communicator;
      }
      /** Element cycles done so far on this rank (for performance figures). */
      double
      element_cycles() const
      {
        return local_element_cycles;
      }

      /** Wall-clock seconds spent in each part of the loop on this rank. */
      const Timings &
      get_timings() const
      {
        return timings;
      }

    private:
      // The parts of a checkpoint (checkpoint.cc).
      /** The mesh, elements and nodal values from DIR/cells.data, on the coarse mesh just created. */
      void
      read_cell_records(const std::string &directory, const unsigned int stride, const unsigned int points);
      // The stages of advance(), in their order.
      /** u^{n+1} = u^n + Δt v^{n+½}. */
      void
      update_displacements();
      /**
       * The non-local failure measures of the step's start (doc/ice_model.md,
       * "Non-local failure"): each averaged element's pressure, with a fading
       * element's released tension taken off, and strain measure, averaged.
       */
      void
      average_failure_measures();
      /** f^{n+1}: the elements' internal forces and the surface pressure, summed over the ranks. */
      KernelTotals
      compute_element_forces(const double t_new);
      /**
       * The impulses of the subcycled parts whose interval ends in this
       * step, added to f^{n+1} (solver/subcycling.h); returns the elements
       * computed.
       */
      unsigned int
      add_subcycled_forces(KernelTotals &totals);
      /** The penalty contact forces at u^{n+1}; returns the work of moving rigid partners. */
      double
      add_contact_forces(const Contact::Step &step);
      /** Δt^{n+3/2}: the stable step every 'Time/Update interval' steps, at most 1.05 Δt. */
      double
      next_time_step();
      /**
       * v^{n+3/2} = v^{n+½} + Δt_mean M⁻¹ f^{n+1} with damping, mass scaling,
       * constraint contact and prescribed velocities; the kinetic energy
       * product and the external work of this step.
       */
      void
      update_velocities(const Contact::Step &step, const double dt_new, double rigid_partner_work);
      /** An InstabilityError naming an element at @p not_finite if any rank passes one >= 0 (collective). */
      void
      throw_if_not_finite(const int not_finite, const double t_new) const;

      /**
       * The work of an element of part @p part per step relative to a
       * one-point hexahedron ('Element/Solid shell/Partition weight' for
       * solid shells, else 1), divided by the part's subcycling rate, by
       * which the ranks are balanced.
       */
      double
      part_weight(const unsigned int part) const;
      /** Move cells to new owners by part_weight() once the subcycling rates are known (collective). */
      void
      rebalance_for_rates();
      /**
       * Drop the bodies' serial meshes once the distributed mesh and the
       * temperatures are set up (every rank holds them whole, about 0.35 KB
       * per element; nothing reads them later).
       */
      void
      release_body_meshes();
      /** The mesh's DoFs for the current FE indices; the nodal vectors laid out on them, with X. */
      void
      distribute_and_build();
      /**
       * (Re)build the elements, their sets and the non-local averaging from
       * the owned cells with elements (ElementBuilder::build() for
       * @p previous and @p previous_index).
       */
      void
      build_elements(const ElementArrays *previous, const std::vector<int> &previous_index);
      /**
       * Everything the nodes take from the current elements: the lumped
       * mass, the node sets, the prescribed and pressure loads, the mass
       * damping, the exterior surface and the thickness fibres of mass
       * scaling. Setup, erosion and
       * resume all call this one function, so none of them can leave a part
       * out (a resume that skipped the mass scaling ran the hull unscaled at
       * the scaled time step).
       */
      void
      build_nodal_data();
      /**
       * The run's stable step with safety factor and bulk viscosity; with
       * @p part_steps, also each part's (for the subcycling rates).
       */
      double
      estimate_stable_time_step(std::vector<double> *part_steps = nullptr) const;
      /**
       * "body 'b', component 'c', reference position (x)" of element @p e
       * of the rank that passes e >= 0 (the lowest such rank), or empty if
       * none does (collective).
       */
      std::string
      describe_element(const int e) const;
      /**
       * Failed elements leave the model: out of the element arrays, their
       * mass off the nodes, their faces off the contact surfaces. Their
       * cells keep their DoFs ("departed") until compact_departed_cells()
       * is worth its cost ('Erosion/Compaction fraction') or the ranks need
       * rebalancing.
       */
      void
      remove_failed_elements();
      /**
       * Fragments of at most 'Erosion/Fragment size limit' elements fail
       * with their energy moved to the eroded terms, as a failing element's
       * (doc/formulation.md, "Small spinning fragments").
       */
      void
      fail_small_fragments();
      /**
       * Switch departed cells to FE_Nothing and redistribute the DoFs; if
       * @p rebalance, the cells first move to new owners with their
       * CellRecord (solver/cell_transfer.h).
       */
      void
      compact_departed_cells(const bool rebalance, ElementArrays previous,
                             std::vector<int> previous_index);
      /** ½ Σ m v² over the owned DoFs. */
      double
      local_kinetic_energy() const;
      /** What the contact interfaces see of the current mesh and vectors. */
      Contact::SolverView
      contact_view() const;
      /** The nodal vectors that travel with their cells through erosion. */
      std::vector<VectorType *>
      nodal_fields();

      MPI_Comm                                    communicator;
      std::vector<Body>                           bodies;
      std::vector<Part>                           parts;
      ElementSettings                             element_settings;
      TimeSettings                                time;

      /** The mesh of all bodies, its DoFs and which cells carry elements. */
      DistributedMesh mesh;
      /** The contact interfaces with their nodal histories. */
      ContactInterfaces contacts;

      /** X, u, v, f, the lumped mass, reactions and damping forces, with the scheme's updates. */
      NodalState nodal;
      /** Prescribed velocities, pressure, mass damping and gravity on the nodes. */
      NodalLoads loads;
      /**
       * v^{n+½} of the owned entries before this step's update to v^{n+3/2}:
       * a node that loses all its mass by erosion takes its kinetic term
       * ½ m v^{n+½}·v^{n+3/2} (remove_failed_elements()). Kept only in
       * the steps that may remove elements, valid within advance() only.
       */
      std::vector<double> velocity_before_update;

      ElementArrays                                                      elements;
      /** The averaged measures of a non-local failure criterion (elements.nonlocal_pressure, _strain). */
      NonlocalAverage                                                    nonlocal_average;
      /** The boundary, then the interior elements of each part on this rank. */
      ElementSets element_sets;
      std::vector<typename dealii::DoFHandler<3>::active_cell_iterator>  element_cells;
      /** The owned nodes, their bodies and the probes' nodes. */
      NodeSets node_sets;
      /** The exterior surface of the active cells. */
      Contact::ExteriorSurface surface;
      /** Selective mass scaling of the solid-shell thickness modes. */
      SelectiveMassScaling mass_scaling;
      /** The parts' rates of multi-rate time stepping and their intervals' start. */
      Subcycling subcycling;
      double       current_time = 0;
      double       dt           = 0;
      unsigned int step_number  = 0;
      unsigned int steps_since_dt_update = 0;

      EnergyAccount energy;  ///< this rank's share of the energy account
      ErosionLedger erosion; ///< failed, removed and departed elements; when the next removal is due
      double        local_element_cycles = 0;
      Timings       timings;
    };
  } // namespace Solver
} // namespace IceImpact
