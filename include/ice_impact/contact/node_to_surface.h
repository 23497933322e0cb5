#pragma once

#include <deal.II/base/partitioner.h>

#include <ice_impact/contact/contact_interface.h>
#include <ice_impact/contact/exterior_surface.h>

#include <functional>
#include <memory>

namespace IceImpact
{
  namespace Contact
  {
    /** Search and penetration settings of a node-to-surface interface. */
    struct NodeToSurfaceSettings
    {
      /**
       * Search margin as a fraction of the smallest surface face size: pairs
       * closer than this are candidates, and the search is re-run as soon
       * as the surface may have moved by half of it (see search_due()).
       */
      double margin_factor = 0.5;
      /**
       * A node behind a face by more than this fraction of the face's size
       * is not in contact with it (it has passed through, or the face lies
       * across the body), as LS-DYNA's penetration depth check.
       */
      double max_penetration_factor = 0.5;
      /**
       * 'penalty' (false): springs k = s m / Δt²; 'kinematic' (true):
       * velocity constraints that close every predicted penetration, as
       * LS-DYNA's constraint contact (doc/formulation.md, "Kinematic
       * node-to-surface contact").
       */
      bool kinematic = false;
      /**
       * Penalty method only. false ('elastic'): the springs push until
       * their compression is gone, and give back what they stored. true
       * ('no push'): a pair's normal force never exceeds the force that
       * stops its approach within the step, so that bodies part with the
       * velocities their own stresses give them, the springs' compression
       * left behind as dissipation (doc/formulation.md, "Penalty release").
       */
      bool release_without_push = false;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * Symmetric node-to-surface penalty contact between the exterior
     * surfaces of the bodies (the engine of the "single surface" and "two
     * surface" interfaces). Every owned surface node (slave) is checked
     * against the surface faces (masters) that the pairing rule allows:
     * with each node both slave and, through its faces, master, the
     * treatment is two-pass (symmetric) by construction. A node never
     * contacts the faces of its own cells.
     *
     * Per pair: closest-point projection onto the bilinear face, gap g
     * along its outward normal; for -d_max < g < 0 the normal force
     * k |g| with k = s min(m_node, m_face) / Δt² (LS-DYNA SOFT=1-like: the
     * contact frequency stays below sqrt(2 s)/Δt, so contact never limits
     * the stable step), and Coulomb friction μ k |g| against the relative
     * tangential velocity, capped at the force that stops the relative
     * sliding within the step (regularised: no stick-slip chatter, always
     * dissipative). Reactions go to the face nodes with the shape function
     * weights, so that momentum is conserved exactly.
     *
     * MPI: faces of other ranks near this rank's surface nodes (bounding
     * boxes exchanged with Utilities::MPI::some_to_some) are copied here,
     * and their nodes become ghosts of the interface's own vectors; the
     * forces on them go back to their owners by compress(add).
     * Search: a bucket grid over the faces' bounding boxes, rebuilt when
     * the fastest surface node may have moved by half the margin.
     */
    class NodeToSurface
    {
    public:
      /** Whether a node of body @p node_body may touch a face of body @p face_body. */
      using PairingRule = std::function<bool(unsigned int node_body, unsigned int face_body)>;

      explicit NodeToSurface(const NodeToSurfaceSettings &settings = NodeToSurfaceSettings());

      /** Which bodies may touch; set before the first setup(). */
      void
      set_pairing(const PairingRule &rule)
      {
        pairing = rule;
      }

      /** Take the surface of @p view (after setup or erosion) and search. */
      void
      setup(const SolverView &view, const ContactSettings &contact, const bool initial);

      ContactTotals
      compute_forces(const Step &step, NodalHistory &history, VectorType &force);

      /**
       * Kinematic method only (else nothing): change the free velocities
       * v^{n+3/2} in @p velocity so that no node is behind a face at
       * t^{n+2}; see Interface::correct_velocities().
       */
      ContactTotals
      correct_velocities(const Step &      step,
                         const double      next_step,
                         const double      step_mean,
                         const VectorType &force,
                         VectorType &      velocity,
                         NodalHistory &    history,
                         double &          kinetic_correction);

      /**
       * The springs' mean compression Σ m_i c_i / Σ m_i over the owned
       * slaves whose spring is compressed, c_i their depth behind the face
       * in @p state (see spring_depth()); zero for the kinematic method
       * (collective) [m].
       */
      double
      spring_compression(const VectorType &state) const;

      /** Friction work of all steps so far on this rank (part of contact_work). */
      double
      friction_dissipation() const
      {
        return friction_work;
      }

      /**
       * What decides the searches and the friction account, for a
       * checkpoint: global {search margin, motion since the last search,
       * searches}, local {friction work}. The candidates themselves are
       * searched anew on resume (doc/running.md, "Checkpoint and restart").
       */
      void
      save_state(std::vector<double> &global, std::vector<double> &local) const
      {
        global = {margin, moved, static_cast<double>(searches)};
        local  = {friction_work};
      }
      void
      load_state(const std::vector<double> &global, const std::vector<double> &local);

      /** Whether set_pairing() was called. */
      bool
      has_pairing() const
      {
        return static_cast<bool>(pairing);
      }

      /** Searches done so far. */
      unsigned int
      n_searches() const
      {
        return searches;
      }

      /** Deepest penetration found at the last setup (≤ 0 means none) [m]. */
      double
      initial_penetration() const
      {
        return deepest_initial;
      }

    private:
      struct Face
      {
        std::array<unsigned int, 4> nodes; ///< local index in the interface vectors
        SurfaceFace                 source;
      };

      /**
       * A face's mean plane and extent, for the cheap tests that spare most
       * candidates the projection: centre, unit normal (from the
       * diagonals), radius of the vertices about the centre, warp (largest
       * distance of a vertex from the plane) and size √(area).
       */
      struct FacePlane
      {
        double center[3], normal[3], radius, warp, size;

        /** Normal distance of @p x from the plane, squared lateral distance from the centre. */
        void
        distances(const double *x, double &normal_distance, double &lateral_squared) const;

        /**
         * Whether @p x may lie on the face within @p front in front of it,
         * @p behind behind it and @p lateral beyond its edge.
         */
        bool
        may_touch(const double *x, const double front, const double behind, const double lateral) const;
      };

      static FacePlane
      plane_of(const double (&xa)[4][3]);

      struct Projection;
      static Projection
      project(const double *x, const double (&xa)[4][3]);
      /**
       * The face that slave @p s has entered (-1 if none), and where; if
       * @p on_a_face is given, it is set when the node lies on a face
       * (gap within 1e-6 of the face size of zero). @p last_gap: the
       * node's gap at the last step if it was in contact then (it keeps
       * to the face that continues it), else null.
       */
      int
      entered_face(const unsigned int s, Projection &point, bool *on_a_face = nullptr,
                   const double *last_gap = nullptr) const
      {
        return entered_face(s, position, planes, point, on_a_face, last_gap);
      }
      /** The same in the configuration of nodal positions @p x and face planes @p p. */
      int
      entered_face(const unsigned int             s,
                   const VectorType &             x,
                   const std::vector<FacePlane> & p,
                   Projection &                   point,
                   bool *                         on_a_face = nullptr,
                   const double *                 last_gap  = nullptr) const;
      /**
       * Depth g - g₀ < 0 that the penalty spring of a node in contact
       * with gap @p gap sees, from its penetration offset g₀ kept in
       * @p state (offset, in-contact flag, last depth), which is updated;
       * @p vn is the relative normal velocity, @p size the face's.
       */
      static double
      spring_depth(const double gap, const double vn, const double dt, const double size, double *state);
      /**
       * The force @p f on slave @p s from face @p chosen, where it entered
       * it at @p contact_point (the face's nodes take -N_a f): spring,
       * dashpot and Coulomb friction, whose dissipation is booked; false
       * (and no force) if the spring is not compressed.
       */
      bool
      pair_force(const unsigned int s, const unsigned int chosen, const Projection &contact_point, const double dt,
                 double *history_entry, double (&f)[3]);
      /**
       * Kinematic method: the face that slave @p s, at the predicted
       * positions, is behind and approaches fastest (-1 if none), the
       * projection there and the node's gap to it now.
       */
      int
      approached_face(const unsigned int s, Projection &point, double &now_gap) const;
      /** Planes of the faces @p which from the current positions. */
      void
      update_planes(const std::vector<unsigned int> &which)
      {
        update_planes(which, position, planes);
      }
      /** Planes @p p of the faces @p which from the nodal positions @p x. */
      void
      update_planes(const std::vector<unsigned int> &which, const VectorType &x,
                    std::vector<FacePlane> &p) const;
      void
      search();
      /** The faces within reach of this rank's slaves, and the vectors that hold their nodes. */
      void
      exchange_faces();
      /**
       * This rank's faces and those of other ranks within reach of its
       * slaves' box (collective).
       */
      std::vector<SurfaceFace>
      faces_within_reach() const;
      /**
       * The interface's vectors: the solver's owned range with the
       * non-owned nodes of @p known as ghosts, rebuilt when any rank's
       * ghosts changed (collective).
       */
      void
      reinit_vectors(const std::vector<SurfaceFace> &known);
      void
      gather_nodal_values(const bool with_mass);
      bool
      search_due(const double time_step);

      NodeToSurfaceSettings parameters;
      PairingRule           pairing;
      ContactSettings       contact;
      SolverView            view{};

      std::vector<unsigned int> slaves;      ///< owned surface nodes (local index)
      std::vector<unsigned int> slave_bodies;
      std::vector<dealii::types::global_dof_index> slave_dofs;
      std::vector<SurfaceFace>  owned_faces;
      std::vector<Face>         faces;       ///< owned and received from other ranks
      std::vector<FacePlane>    planes;      ///< of faces, current

      std::shared_ptr<dealii::Utilities::MPI::Partitioner> partitioner;
      VectorType position, velocity, mass, force_buffer;
      /**
       * 'no push' release: the nodes' accelerations f / m from the forces
       * of this step before this interface's, for the approach the pairs
       * would have without contact.
       */
      VectorType acceleration;
      /** Fill acceleration from the nodal forces @p force (collective). */
      void
      gather_accelerations(const VectorType &force);
      /** Kinematic method: predicted positions, velocity changes and their counts. */
      VectorType predicted, correction, constraints;
      std::vector<FacePlane> predicted_planes;
      /** A kinematic constraint of one sweep: slave, face and what its impulse needs. */
      struct Constraint
      {
        unsigned int slave, face;
        double       N[4], normal[3], closing, slip[3], node_weight, face_weight;
      };
      /** Kept between steps, so that the time loop does not allocate. */
      std::vector<Constraint> active;
      std::vector<bool>       touched; ///< slaves in a constraint this step
      double                  predicted_step = 0; ///< Δt^{n+3/2} of the prediction
      /** One sweep's constraints at the predicted positions (active, constraints). */
      void
      collect_constraints();
      /** Apply the sweep's impulses, scaled by their row sums, to velocity. */
      void
      apply_constraints();

      /** Candidate faces of slave i: candidates[offsets[i] .. offsets[i+1]). */
      std::vector<unsigned int> offsets, candidates;
      /**
       * Every face some slave has as candidate, once: until the next search
       * only their planes are read, so only theirs are kept current.
       */
      std::vector<unsigned int> candidate_faces;
      double       margin        = 0;
      double       moved         = 0; ///< bound on any surface node's motion since the search
      /**
       * Where each slave was at the last search (3 per slave), and a bound
       * on the motion before those positions were taken (nonzero only after
       * a resume, which searches at the checkpoint's positions).
       */
      std::vector<double> searched_at;
      double              moved_before = 0;
      double       largest_approach = 0; ///< bound on two surface nodes' approach in this step
      double       friction_work = 0;
      double       deepest_initial = 0;
      unsigned int searches      = 0;
    };

    /**
     * What the single- and two-surface interfaces share: the engine, the
     * check of the start configuration and the force sweep; they differ in
     * their pairing rule and parameters.
     */
    class NodeToSurfaceInterface : public Interface
    {
    public:
      void
      setup(const SolverView &view, const bool initial) override;

      ContactTotals
      compute_forces(const Step &step, NodalHistory &history, VectorType &force) override;

      void
      save_state(std::vector<double> &global, std::vector<double> &local) const override
      {
        engine.save_state(global, local);
      }
      void
      load_state(const std::vector<double> &global, const std::vector<double> &local) override
      {
        engine.load_state(global, local);
      }

      ContactTotals
      correct_velocities(const Step &      step,
                         const double      next_step,
                         const double      step_mean,
                         const VectorType &force,
                         VectorType &      velocity,
                         NodalHistory &    history,
                         double &          kinetic_correction) override
      {
        return engine.correct_velocities(step, next_step, step_mean, force, velocity, history,
                                         kinetic_correction);
      }

      /** Friction work of all steps so far, all ranks (collective) [J]. */
      double
      friction_dissipation() const;

      /** The sum over all surface nodes, with the springs' compression (collective). */
      ContactReport
      report(const double time, const NodalHistory &history, const bool with_areas) const override;

    protected:
      /**
       * Which bodies of @p view may touch, from the interface's 'Bodies'
       * entry; throws an InputError for unknown or unsuitable bodies.
       */
      virtual NodeToSurface::PairingRule
      pairing_rule(const SolverView &view) const = 0;

      /** Index of body @p name in @p view; an InputError naming @p parameter if unknown. */
      static unsigned int
      body_index(const SolverView &view, const std::string &name, const std::string &parameter);

      /** Throw the input error for bodies that overlap by @p depth at t = 0. */
      virtual void
      report_overlap(const double depth) const = 0;

      NodeToSurface engine;
    };
  } // namespace Contact
} // namespace IceImpact
