#include <ice_impact/material/ice_failure_criterion.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <sstream>

namespace IceImpact
{
  namespace Material
  {
    namespace
    {
      /** Paper Eq. (2): its constants and whether it erodes. */
      void
      declare_equation_2(dealii::ParameterHandler &prm)
      {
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
      }


      /** What meeting the cut-off does, and the crack speed and fracture energy of its options. */
      void
      declare_tensile_failure(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Tensile failure", "erode",
                          dealii::Patterns::Selection(
                            "erode|erode (instant)|erode (crack speed)|erode (crack band)|"
                            "pressure only|pressure cap"),
                          "What meeting the cut-off pressure does. 'erode' or 'erode (instant)': "
                          "the element is deleted at once (paper §2.3, the default). 'erode "
                          "(crack speed)': the element fades over the time a crack takes to "
                          "cross it, h_e / v_c (h_e = V^(1/3), v_c = 'Crack speed'): its "
                          "damage d grows by dt v_c / h_e per step, its stress is (1 - d) "
                          "sigma + d min(sigma_m, 0) I (tension released, compression kept), "
                          "and it erodes when d reaches 1 (doc/ice_model.md, 'Tensile "
                          "failure at crack speed'). 'erode (crack band)': the element's "
                          "tensile mean stress softens linearly to zero while its volumetric "
                          "strain grows from the cut-off's by 2 G_f / (sigma_t h_e) (Bazant & Oh "
                          "1983; G_f = 'Fracture energy', sigma_t = -p_cutoff), then it erodes; "
                          "an element larger than 2 G_f K / sigma_t^2 would have to snap back "
                          "and fails at once instead, which the run reports (doc/ice_model.md, "
                          "'Crack band'). 'pressure only': the ice "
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
        prm.declare_entry("Crack speed", "0.3 c_R", dealii::Patterns::Anything(),
                          "v_c of 'Tensile failure = erode (crack speed)': 'F c_R', a fraction "
                          "F of the material's Rayleigh wave speed (the limit of a brittle "
                          "crack), or a speed in m/s. Default 0.3 c_R (560 m/s for the paper's "
                          "ice): within the few hundred to a thousand m/s measured for cracks "
                          "in fresh-water ice (Gluschenkov & Petrenko 1994); cracks in sea ice "
                          "and in double-cantilever specimens run at 10-20 m/s (Parsons et al. "
                          "1987). doc/ice_model.md.");
        prm.declare_entry("Fracture energy", "1", dealii::Patterns::Double(0),
                          "G_f [J/m^2] of 'Tensile failure = erode (crack band)': the energy a "
                          "tensile crack dissipates per unit area. Default 1 J/m^2, G = K_Ic^2 "
                          "(1 - nu^2) / E for the fracture toughness K_Ic = 0.1 MPa m^(1/2) of "
                          "fresh-water and sea ice in the laboratory (Schulson & Duval 2009). "
                          "doc/ice_model.md, 'Crack band'.");
      }


      /** The strain criterion's measure and the lengths that regularise the two tests. */
      void
      declare_strain_measure(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Regularisation size", "0", dealii::Patterns::Double(0),
                          "h_ref [m]: an element of size h_e = V^(1/3) fails by the strain "
                          "criterion at eps_f h_ref / h_e, so that the crushing displacement at "
                          "failure eps_f h_e does not depend on the mesh: that of an element "
                          "of size h_ref, such as the 50 mm at which the criterion was used "
                          "(paper §3.1, after Gao et al. 2015). 0 (default): eps_f as Eq. (2) "
                          "states it, for every element size. doc/ice_model.md, 'Size-"
                          "regularised strain criterion'.");
        prm.declare_entry("Nonlocal length", "0.1", dealii::Patterns::Double(0),
                          "l [m]: the tensile test of the erosion choices of 'Tensile failure' "
                          "compares the cut-off with the pressure averaged over a length l "
                          "around the element (Pijaudier-Cabot & Bazant 1987), so that a crack "
                          "needs a tensile zone of size l, not one element's stress, to start "
                          "and to grow. The solver averages by repeated node-element passes, "
                          "round(2 l^2 / h^2) of them for the body's mean element size h "
                          "(at least one), each widening the kernel's variance by h^2 / 2 per "
                          "direction; the average lags one step. A numerical length, not a "
                          "property of ice: at least the largest element size of the meshes "
                          "compared. Default 0.1 (with 'Nonlocal strain = true'): the criterion "
                          "whose pressure-area curve holds at another time step, bulk "
                          "viscosity, plate speed and mesh (doc/validation_sphere_rigid_plate.md, "
                          "'Non-local failure'). 0: each element's own values, the paper's "
                          "local criterion. doc/ice_model.md, 'Non-local failure'.");
        prm.declare_entry("Nonlocal strain", "true", dealii::Patterns::Bool(),
                          "With 'Nonlocal length' > 0: whether the strain criterion, too, "
                          "reads averaged values -- the equivalent plastic strain measure and "
                          "the pressure of eps_f(p), each averaged over the same length -- so "
                          "that a crushed layer thinner than l erodes when its crushing "
                          "displacement, not its strain, reaches eps_f l. true (default): both "
                          "tests are non-local; false: only the tensile test, the strain "
                          "criterion keeps each element's own values. doc/ice_model.md, "
                          "'Non-local failure'.");
        prm.declare_entry("Equivalent plastic strain", "accumulated",
                          dealii::Patterns::Selection("accumulated|total"),
                          "Strain compared with eps_f. 'accumulated': sum over steps of "
                          "sqrt(2/3 d(eps_p):d(eps_p)) (default, doc/ice_model.md); 'total': "
                          "sqrt(2/3 eps_p:eps_p) of the plastic strain tensor, as paper "
                          "Eq. (2) is literally written.");
      }
    } // namespace


    void
    IceFailureCriterion::declare_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Failure");
      declare_equation_2(prm);
      declare_tensile_failure(prm);
      declare_strain_measure(prm);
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
      tensile_failure = tensile == "pressure only"       ? TensileFailure::pressure_only :
                        tensile == "pressure cap"        ? TensileFailure::pressure_cap :
                        tensile == "erode (crack speed)" ? TensileFailure::erode_at_crack_speed :
                        tensile == "erode (crack band)"  ? TensileFailure::erode_in_crack_band :
                                                           TensileFailure::erode;
      {
        const std::string  text = prm.get("Crack speed");
        std::istringstream words(text);
        double             value = 0;
        std::string        unit, rest;
        require(read_number(words, value) && value > 0, "Crack speed",
                "must be a positive number, 'F c_R' or a speed in m/s, got '" + text + "'");
        words >> unit;
        std::getline(words, rest);
        require((unit.empty() || unit == "c_R") && rest.find_first_not_of(" \t") == std::string::npos,
                "Crack speed", "must be 'F c_R' or a speed in m/s, got '" + text + "'");
        crack_speed_of_rayleigh = unit == "c_R" ? value : 0.;
        crack_speed             = unit == "c_R" ? 0. : value;
        require(unit != "c_R" || value <= 1, "Crack speed",
                "a crack cannot outrun the Rayleigh wave: the fraction must be at most 1, got '" +
                  text + "'");
      }
      fracture_energy        = get_number(prm, "Fracture energy");
      regularisation_size    = get_number(prm, "Regularisation size");
      nonlocal_length        = get_number(prm, "Nonlocal length");
      nonlocal_strain        = prm.get_bool("Nonlocal strain");
      require(tensile_failure != TensileFailure::erode_in_crack_band || fracture_energy > 0,
              "Fracture energy", "must be positive for 'Tensile failure = erode (crack band)'");
      require(tensile_failure != TensileFailure::erode_in_crack_band || cutoff_pressure < 0,
              "Cut-off pressure", "must be negative for 'Tensile failure = erode (crack band)'");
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
