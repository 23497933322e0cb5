#include <ice_impact/material/ice_failure_criterion.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>

namespace IceImpact
{
  namespace Material
  {
    void
    IceFailureCriterion::declare_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Failure");
      prm.declare_entry("Erosion", "true", dealii::Patterns::Bool(),
                        "Whether failed ice elements are eroded (paper §2.3). 'false' "
                        "switches the whole criterion off, the tensile cut-off "
                        "(whichever 'Tensile failure') included.");
      prm.declare_entry("Initial failure strain", "0.01", dealii::Patterns::Double(0),
                        "eps0 of paper Eq. (2). Not stated in the paper; 0.01 is the "
                        "value used with this criterion by Gao et al. (2015).");
      prm.declare_entry("Reference pressure", "1e8", dealii::Patterns::Double(),
                        "p_ref of paper Eq. (2) [Pa] (the paper writes p/10^8).");
      prm.declare_entry("Pressure shift", "0.6", dealii::Patterns::Double(),
                        "The constant 0.6 of paper Eq. (2).");
      prm.declare_entry("Cut-off pressure", "-2e6", dealii::Patterns::Double(),
                        "p_cutoff of paper Eq. (2) [Pa], compression positive: an "
                        "element with p below it (tension) fails. Not stated in the "
                        "paper; -2 MPa is the literature value.");
      prm.declare_entry("Tensile failure", "erode",
                        dealii::Patterns::Selection("erode|pressure only|pressure cap"),
                        "What meeting the cut-off pressure does. 'erode': the element "
                        "is deleted (paper §2.3, the default). 'pressure only': the ice "
                        "cracks -- its stress drops to zero and from then on it carries "
                        "hydrostatic compression only (p = max(0, p - K tr(de))), "
                        "like crushed ice that stays in the load path; all its "
                        "deviatoric strain counts as plastic, and it erodes by the "
                        "strain criterion eps_eq > eps_f(p). 'pressure cap': the "
                        "pressure is limited, p >= p_cutoff, and the shear bounded by "
                        "the yield surface at p_cutoff, J2 <= a0 + a1 p_cutoff + a2 "
                        "p_cutoff^2; the volumetric excess is plastic opening strain "
                        "(it counts in eps_eq). No erosion by tension; the strain "
                        "criterion still erodes. Every choice acts only with "
                        "Erosion = true (doc/ice_model.md).");
      prm.declare_entry("Equivalent plastic strain", "accumulated",
                        dealii::Patterns::Selection("accumulated|total"),
                        "Strain compared with eps_f. 'accumulated': sum over steps of "
                        "sqrt(2/3 d(eps_p):d(eps_p)) (default, doc/ice_model.md); 'total': "
                        "sqrt(2/3 eps_p:eps_p) of the plastic strain tensor, as paper "
                        "Eq. (2) is literally written.");
    }


    void
    IceFailureCriterion::parse_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Failure");
      enabled                = prm.get_bool("Erosion");
      initial_failure_strain = get_number(prm, "Initial failure strain");
      reference_pressure     = get_number(prm, "Reference pressure");
      pressure_shift         = get_number(prm, "Pressure shift");
      cutoff_pressure        = get_number(prm, "Cut-off pressure");
      const std::string tensile = prm.get("Tensile failure");
      tensile_failure = tensile == "pressure only" ? TensileFailure::pressure_only :
                        tensile == "pressure cap"  ? TensileFailure::pressure_cap :
                                                     TensileFailure::erode;
      strain_measure         = prm.get("Equivalent plastic strain") == "total" ?
                                 StrainMeasure::total :
                                 StrainMeasure::accumulated;
      require(reference_pressure > 0, "Reference pressure", "must be positive");
      require(cutoff_pressure <= 0, "Cut-off pressure",
              "must not be positive (it is a tensile limit, compression positive)");
    }


    double
    IceFailureCriterion::strain_measure_of(const PointState &state) const
    {
      if (strain_measure == StrainMeasure::accumulated)
        return state.equivalent_plastic_strain;
      return std::sqrt(2. / 3. * (state.plastic_strain * state.plastic_strain));
    }
  } // namespace Material
} // namespace IceImpact
