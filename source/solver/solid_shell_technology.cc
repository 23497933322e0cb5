// The solid-shell element as an element technology, and its entries
// ('Element/Solid shell').

#include <ice_impact/solver/solid_shell_kernel.h>
#include <ice_impact/solver/solid_shell_technology.h>
#include <ice_impact/utilities/input_error.h>

namespace IceImpact
{
  namespace Solver
  {
    SolidShellTechnology::SolidShellTechnology(const SolidShellSettings &settings)
      : settings(settings)
    {}


    void
    SolidShellTechnology::declare_parameters(dealii::ParameterHandler &prm)
    {
      SolidShellSettings::declare_parameters(prm);
    }


    void
    SolidShellTechnology::parse_parameters(dealii::ParameterHandler &prm)
    {
      settings.parse_parameters(prm);
    }


    void
    SolidShellTechnology::check_material(const Material::Interface &model, const std::string &entry) const
    {
      // The thickness strain and hourglass stiffnesses are those of
      // isotropic elasticity (doc/formulation.md, "Solid-shell element").
      require(model.is_rigid() || model.isotropic_elasticity() != nullptr, entry,
              "'solid shell' needs a material model with isotropic elasticity");
    }


    unsigned int
    SolidShellTechnology::points_per_element() const
    {
      return settings.thickness_points;
    }


    std::array<unsigned int, 8>
    SolidShellTechnology::vertex_order(const double (&X)[8][3]) const
    {
      return SolidShell::thickness_order(X);
    }


    std::array<double, 3>
    SolidShellTechnology::pair_mass(const double (&X)[8][3], const double density) const
    {
      if (!settings.mass_scaling)
        return {{0, 0, 0}};
      return SolidShell::pair_mass(X, density, settings.mass_scaling_ratio, settings.mass_scaling_length);
    }


    bool
    SolidShellTechnology::has_thickness_modes() const
    {
      return true;
    }


    bool
    SolidShellTechnology::regularises_failure() const
    {
      return false;
    }


    double
    SolidShellTechnology::partition_weight() const
    {
      return settings.partition_weight;
    }


    KernelTotals
    SolidShellTechnology::internal_forces(const Material::Interface &model,
                                          const ElementSettings &    element_settings,
                                          const double               time_step,
                                          const NodalView &          nodal,
                                          ElementArrays &            elements,
                                          const unsigned int         begin,
                                          const unsigned int         end) const
    {
      return compute_solid_shell_forces(model, element_settings, settings, time_step, nodal, elements, begin, end);
    }


    double
    SolidShellTechnology::stable_time_step(const Material::Interface &model,
                                           const NodalView &          nodal,
                                           const ElementArrays &      elements,
                                           const unsigned int         begin,
                                           const unsigned int         end,
                                           const bool                 current_configuration) const
    {
      return solid_shell_stable_time_step(model, nodal, elements, begin, end, current_configuration,
                                          settings.mass_scaling, settings.mass_scaling_length);
    }


    void
    SolidShellSettings::declare_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Solid shell");
      prm.declare_entry("Thickness points", "5", dealii::Patterns::Integer(1, max_thickness_points),
                        "Gauss points through the thickness at the in-plane centre of a "
                        "solid-shell element (bodies with 'Element technology = solid "
                        "shell'). Elastic bending is exact from 2; 5 Gauss points give the "
                        "fully plastic moment within 5.5 % (5 Lobatto points: 8.7 %), "
                        "LS-DYNA's recommendation for plastic shells.");
      prm.declare_entry("Hourglass scale", "1", dealii::Patterns::Double(0),
                        "Scale of the physical hourglass stiffnesses of the solid shell: 1 "
                        "gives each of its six hourglass modes the energy its strains have "
                        "in a rectangular element, without the terms that lock "
                        "(doc/formulation.md, 'Solid-shell element').");
      prm.declare_entry("Mass scaling", "true", dealii::Patterns::Bool(),
                        "Selective mass scaling of the through-thickness modes (Olovsson "
                        "et al. 2005): mass on the relative motion of each element's "
                        "top/bottom node pairs only, so that the stable step follows from "
                        "the in-plane size; rigid-body translation keeps its mass. The "
                        "added mass is reported. false: the thickness sets the step.");
      prm.declare_entry("Mass scaling ratio", "1", dealii::Patterns::Double(0.1, 10),
                        "The stable step of the mass-scaled thickness modes as a multiple "
                        "of the element's in-plane step l/c; 1: they no longer limit it.");
      prm.declare_entry("Mass scaling length", "0", dealii::Patterns::Double(0),
                        "Smallest in-plane length [m] that mass scaling aims at. Where "
                        "three plates cross, a cell is short in all three directions "
                        "(e.g. 14 x 14 x 20 mm) and would set the step; with this length "
                        "(e.g. the plates' 0.225 m mesh size) it gets pair mass across every "
                        "direction shorter than it, and steps like the plates. 0: each "
                        "cell's own in-plane length.");
      prm.declare_entry("Thickness iterations", "4", dealii::Patterns::Integer(0, 20),
                        "Secant iterations (elastic modulus) that make the thickness "
                        "stress uniform through the thickness of an element with plastic "
                        "points; elastic steps are exact without.");
      prm.declare_entry("Partition weight", "4", dealii::Patterns::Double(0.01),
                        "Work of one solid-shell element per step relative to a one-point "
                        "hexahedron, the weight by which the MPI ranks' shares of the cells "
                        "are balanced (doc/formulation.md, 'Mesh and partition'). Measured on "
                        "the paper-resolution FPSO run on 2 ranks, 5 thickness points "
                        "(doc/benchmarks.md, 'MPI').");
    }


    void
    SolidShellSettings::parse_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Solid shell");
      thickness_points     = prm.get_integer("Thickness points");
      hourglass_scale      = get_number(prm, "Hourglass scale");
      mass_scaling         = prm.get_bool("Mass scaling");
      mass_scaling_ratio   = get_number(prm, "Mass scaling ratio");
      thickness_iterations = prm.get_integer("Thickness iterations");
      mass_scaling_length  = get_number(prm, "Mass scaling length");
      partition_weight     = get_number(prm, "Partition weight");
    }


  } // namespace Solver
} // namespace IceImpact

ICE_IMPACT_REGISTER_ELEMENT_TECHNOLOGY(
  IceImpact::Solver::SolidShellTechnology, "solid shell",
  "for plates meshed with one hexahedron through the thickness (the thinnest direction of each "
  "cell), with thickness points, a uniform thickness stress, physical hourglass control and "
  "selective mass scaling of the thickness modes (settings in 'Element/Solid shell'; "
  "doc/formulation.md, 'Solid-shell element').")
