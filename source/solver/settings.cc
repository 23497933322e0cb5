#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/element_technology.h>
#include <ice_impact/solver/explicit_solver.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace Solver
  {
    void
    ElementSettings::declare_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Element");
      prm.declare_entry("Kinematics", "finite deformation",
                        dealii::Patterns::Selection("finite deformation|small strain"),
                        "'finite deformation': strain increments and Hughes-Winget "
                        "rotations on the mid-step configuration, forces on the current "
                        "one (doc/formulation.md). 'small strain': everything on the reference "
                        "configuration, for verification only.");
      prm.declare_entry("Hourglass control", "stiffness",
                        dealii::Patterns::Selection("stiffness|assumed strain"),
                        "How the one-point hexahedron resists its hourglass modes. "
                        "'stiffness': Flanagan-Belytschko, every mode with the stiffness "
                        "that 'Hourglass coefficient' sets. 'assumed strain': the modes get "
                        "the elastic stiffness of the linear strain fields they carry in the "
                        "element's corotational frame, without the shears that lock in "
                        "bending (Belytschko & Bindeman 1993): a beam one element deep "
                        "bends with its beam-theory stiffness (doc/formulation.md, "
                        "'Assumed-strain hourglass control').");
      prm.declare_entry("Hourglass coefficient", "0.05", dealii::Patterns::Double(0, 1),
                        "kappa of the Flanagan-Belytschko stiffness hourglass control of "
                        "the one-point hexahedron ('Hourglass control = stiffness'): mode "
                        "stiffness kappa (lambda + 2 G) V sum_I b_I.b_I / 8. kappa about 0.14 "
                        "reproduces the mode stiffness of a fully integrated cube; 0.05 (our "
                        "default, LS-DYNA recommends 0.03-0.05 for stiffness forms) keeps "
                        "bending soft.");
      prm.declare_entry("Hourglass modulus", "elastic", dealii::Patterns::Selection("elastic|tangent"),
                        "The modulus the hourglass forces of the one-point hexahedron grow "
                        "with, for either 'Hourglass control'. 'elastic': the elastic one, "
                        "whatever the material does. 'tangent': in a step in which the "
                        "element's point flows plastically, the increments are scaled by the "
                        "elastic part of its deviatoric strain increment, |dev(de - de_p)| / "
                        "|dev de|, so that the modes stiffen as the material does and no "
                        "longer store elastic energy in crushed ice; elastic steps, and "
                        "materials that do not yield, are unchanged (doc/formulation.md, "
                        "'Hourglass forces that follow plastic flow').");
      prm.declare_entry("Hourglass tangent floor", "0.05", dealii::Patterns::Double(0, 1),
                        "Smallest scale of the hourglass increments of a plastic step with "
                        "'Hourglass modulus = tangent': perfectly plastic flow would leave the "
                        "modes without any resistance while it lasts.");
      prm.declare_entry("Vectorized kernel", "true", dealii::Patterns::Bool(),
                        "true: the one-point hexahedra and the solid shells are computed as "
                        "many at a time as the CPU has SIMD lanes for doubles (8 with "
                        "AVX-512, 4 with AVX2), one element per lane (the solid shell's "
                        "kinematics and resultants; its material update stays per point). "
                        "false: one at a time with the same arithmetic, the reference the "
                        "vectorised kernels are tested against; results agree to round-off.");
      prm.declare_entry("Bulk viscosity", "true", dealii::Patterns::Bool(),
                        "Linear + quadratic bulk viscosity to damp shock noise; its work is "
                        "reported as an energy term.");
      prm.declare_entry("Bulk viscosity quadratic", "1.5", dealii::Patterns::Double(0),
                        "Quadratic coefficient (LS-DYNA default Q1 = 1.5).");
      prm.declare_entry("Bulk viscosity linear", "0.06", dealii::Patterns::Double(0),
                        "Linear coefficient (LS-DYNA default Q2 = 0.06).");
      ElementTechnologyRegistry::declare_plugin_parameters_in_place(prm);
    }


    void
    ElementSettings::parse_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Element");
      finite_deformation       = prm.get("Kinematics") == "finite deformation";
      hourglass_control        = prm.get("Hourglass control") == "assumed strain" ?
                                   HourglassControl::assumed_strain :
                                   HourglassControl::stiffness;
      hourglass_coefficient    = get_number(prm, "Hourglass coefficient");
      tangent_hourglass        = prm.get("Hourglass modulus") == "tangent";
      hourglass_tangent_floor  = get_number(prm, "Hourglass tangent floor");
      vectorized               = prm.get_bool("Vectorized kernel");
      bulk_viscosity           = prm.get_bool("Bulk viscosity");
      bulk_viscosity_quadratic = get_number(prm, "Bulk viscosity quadratic");
      bulk_viscosity_linear    = get_number(prm, "Bulk viscosity linear");
      technologies.clear();
      for (const std::string &name : ElementTechnologyRegistry::names())
        {
          std::shared_ptr<ElementTechnology> technology = ElementTechnologyRegistry::instantiate(name);
          technology->parse_parameters(prm);
          technologies[name] = technology;
        }
    }


    std::shared_ptr<const ElementTechnology>
    ElementSettings::technology(const std::string &name) const
    {
      const auto parsed = technologies.find(name);
      return parsed != technologies.end() ? parsed->second : default_element_technology(name);
    }


    namespace
    {
      /** The entries of multi-rate time stepping, in subsection "Time" (solver/subcycling.h). */
      void
      declare_subcycling_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Subcycling", "false", dealii::Patterns::Bool(),
                          "Multi-rate time stepping (doc/formulation.md, 'Multi-rate time "
                          "stepping'): the elements of a body component whose stable step "
                          "is at least 2, 4, ... times the run's step compute their forces "
                          "only every 2nd, 4th, ... step and give their nodes the impulse "
                          "of the whole interval (Lew et al. 2003); contact and the other "
                          "components act every step. For a hull whose mass-scaled shells "
                          "step several times longer than the ice (doc/running.md, "
                          "'Multi-rate time stepping').");
        prm.declare_entry("Subcycling largest ratio", "4", dealii::Patterns::Integer(2, 64),
                          "The largest multiple of the run's step a component may take "
                          "with 'Subcycling' (a power of 2). The hull's mass-scaled shells "
                          "of the FPSO study step 2 to 3 times longer than the paper's 50 mm "
                          "ice, so 4 leaves room as crushing shortens the ice's step. With "
                          "contact interfaces at most 2 is used (doc/formulation.md, "
                          "'Multi-rate time stepping': across contact, rate 4 does not keep "
                          "the energy).");
        prm.declare_entry("Subcycling safety factor", "0.9", dealii::Patterns::Double(),
                          "A component steps every r-th step only if r times the run's step "
                          "(grown by the 5 % it may grow until the next estimate) is at most "
                          "this fraction of the component's stable step; in (0, 1]. The "
                          "slower its interval runs to that limit, the more its sharp wave "
                          "fronts differ from the single-rate run (doc/formulation.md, "
                          "'Multi-rate time stepping', with the table): 0.45 for 1 %.");
      }
    } // namespace


    void
    TimeSettings::declare_parameters(dealii::ParameterHandler &prm)
    {
      {
        const ScopedSubsection scope(prm, "Time");
        prm.declare_entry("End time", "0.1", dealii::Patterns::Double(),
                          "Simulated duration [s]; must be positive.");
        prm.declare_entry("Safety factor", "0.9", dealii::Patterns::Double(),
                          "Fraction of the stable time step min(l/c) that is used "
                          "(LS-DYNA TSSFAC default 0.9); in (0, 1].");
        prm.declare_entry("Fixed time step", "0", dealii::Patterns::Double(0),
                          "If positive, this time step [s] is used throughout; it must not "
                          "exceed the stable one. 0: the stable step, re-estimated.");
        prm.declare_entry("Time step update interval", "10", dealii::Patterns::Integer(1),
                          "Steps between estimates of the stable time step (elements "
                          "distort, so it changes during the run).");
        prm.declare_entry("Energy error limit", "0.5", dealii::Patterns::Double(0),
                          "The run stops (as for NaN or an inverted element) when the "
                          "energy balance error |E_total - E_kin,0 - W_ext| / E_scale "
                          "(doc/running.md, 'When a run fails') exceeds this, checked at "
                          "every time-history row: a sound run stays within a few %, so "
                          "0.5 means energy is being created, a blow-up. 0: no check.");
        declare_subcycling_parameters(prm);
      }
      const ScopedSubsection scope(prm, "Erosion");
      prm.declare_entry("Removal interval", "10", dealii::Patterns::Integer(1),
                        "Failed elements carry no stress at once; every this many steps "
                        "they leave the model in one batch: out of the element arrays, "
                        "their mass off their nodes, their faces off the contact "
                        "surfaces.");
      prm.declare_entry("Nonlocal interval", "1", dealii::Patterns::Integer(1),
                        "Steps between updates of the averaged failure measures of a "
                        "non-local criterion ('Failure/Nonlocal length' of the ice): the "
                        "criterion reads the last update, at most this many steps old. "
                        "Each update costs round(2 l^2 / h^2) passes over the elements. "
                        "1 (default): every step; a crack crosses an element in a few "
                        "steps, and at 10 the crack of test crack_front_speed depends on "
                        "the step again (doc/ice_model.md, 'Non-local failure').");
      prm.declare_entry("Compaction fraction", "0.1", dealii::Patterns::Double(0),
                        "Cells of departed elements keep their DoFs until this fraction "
                        "of the active elements has departed since the last compaction; "
                        "then they are switched to FE_Nothing and the DoFs redistributed "
                        "(as also when the ranks need rebalancing). "
                        "Results do not depend on it beyond round-off. 0: compact at "
                        "every removal.");
      prm.declare_entry("Initially eroded", "", dealii::Patterns::Anything(),
                        "Cells whose centre this selector picks ('box x0 y0 z0 x1 y1 z1' "
                        "or 'plane x|y|z VALUE' criteria separated by ';', reference "
                        "coordinates) start eroded: a pre-existing crack or gap through "
                        "the body. Empty: none.");
      prm.declare_entry("Fragment size limit", "0", dealii::Patterns::Integer(0),
                        "At each removal, the elements of every fragment of at most this "
                        "many elements (joined through shared nodes, wholly on one rank) "
                        "fail too, their energy moved to the eroded terms: a free fragment "
                        "one or two elements across that spins gains energy at the stable "
                        "step of the mesh (doc/formulation.md, 'Small spinning "
                        "fragments'). 0: fragments stay.");
      prm.declare_entry("Repartition", "true", dealii::Patterns::Bool(),
                        "Rebalance the MPI ranks after a removal (cell weights along "
                        "the order of the partition: an element's partition weight times "
                        "1000, an eroded cell 1); element history travels with its cell.");
      prm.declare_entry("Repartition imbalance", "0.1", dealii::Patterns::Double(0),
                        "Rebalance only when the busiest rank's work (its elements, a solid "
                        "shell counting 'Element/Solid shell/Partition weight') exceeds (1 + "
                        "this) times the mean: a repartition costs about as "
                        "much as a few hundred steps of its elements, so small "
                        "imbalances are cheaper to keep. 0: after every removal.");
    }


    void
    TimeSettings::parse_parameters(dealii::ParameterHandler &prm)
    {
      {
        const ScopedSubsection scope(prm, "Time");
        end_time        = get_number(prm, "End time");
        safety_factor   = get_number(prm, "Safety factor");
        fixed_time_step = get_number(prm, "Fixed time step");
        update_interval = prm.get_integer("Time step update interval");
        energy_error_limit = prm.get_double("Energy error limit");
        subcycling         = prm.get_bool("Subcycling");
        subcycling_largest_ratio = prm.get_integer("Subcycling largest ratio");
        subcycling_safety_factor = get_number(prm, "Subcycling safety factor");
        require(subcycling_safety_factor > 0 && subcycling_safety_factor <= 1, "Subcycling safety factor",
                "must lie in (0, 1]");
        require((subcycling_largest_ratio & (subcycling_largest_ratio - 1)) == 0, "Subcycling largest ratio",
                "must be a power of 2");
        require(end_time > 0, "End time", "must be positive");
        require(safety_factor > 0 && safety_factor <= 1, "Safety factor", "must lie in (0, 1]");
      }
      const ScopedSubsection scope(prm, "Erosion");
      erosion_interval = prm.get_integer("Removal interval");
      nonlocal_interval = prm.get_integer("Nonlocal interval");
      repartition      = prm.get_bool("Repartition");
      initially_eroded = NodeSelector(prm.get("Initially eroded"), "Initially eroded");
      repartition_imbalance = get_number(prm, "Repartition imbalance");
      compaction_fraction   = get_number(prm, "Compaction fraction");
      fragment_size_limit   = prm.get_integer("Fragment size limit");
    }
  } // namespace Solver
} // namespace IceImpact
