#pragma once

#include <deal.II/base/parameter_handler.h>

#include <ice_impact/utilities/plugin_registry.h>

#include <array>
#include <string>
#include <vector>

namespace IceImpact
{
  namespace MaterialPoint
  {
    /**
     * Components in Voigt order xx, yy, zz, yz, xz, xy. Shear values are
     * tensor components (ε_xy = γ_xy / 2).
     */
    constexpr unsigned int n_components = 6;
    constexpr std::array<std::array<unsigned int, 2>, n_components> voigt_indices{
      {{{0, 0}}, {{1, 1}}, {{2, 2}}, {{1, 2}}, {{0, 2}}, {{0, 1}}}};

    /** How a component is driven during a segment. */
    enum class Control
    {
      strain,
      stress
    };

    /**
     * One leg of a mixed stress/strain path: over @p n_steps equal steps,
     * each component changes by @p increment[c] (a strain or a stress
     * change [Pa] according to @p control[c]) from its value at the start of
     * the segment; a stress-controlled component with increment 0 is held.
     */
    struct PathSegment
    {
      std::array<Control, n_components> control;
      std::array<double, n_components>  increment;
      unsigned int                      n_steps;
    };

    /**
     * A named loading programme for one material point (plugins: uniaxial
     * stress, uniaxial strain, triaxial compression, hydrostatic, pure
     * shear, table). Loading is along x; compression is negative strain.
     */
    class LoadPath
    {
    public:
      virtual ~LoadPath() = default;
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;
      virtual std::vector<PathSegment>
      segments() const = 0;
    };

    using LoadPathRegistry = PluginRegistry<LoadPath>;

    /**
     * Parse a segment list "steps control v1 ... v6; ...", where control is
     * six letters e (strain) or s (stress), e.g. "100 esssss -0.01 0 0 0 0 0".
     * Errors name @p entry.
     */
    std::vector<PathSegment>
    parse_segments(const std::string &text, const std::string &entry);
  } // namespace MaterialPoint
} // namespace IceImpact

#define ICE_IMPACT_REGISTER_LOAD_PATH(Class, name, description) \
  ICE_IMPACT_REGISTER_PLUGIN(::IceImpact::MaterialPoint::LoadPath, Class, name, description)
