// The one-point hexahedron (element_kernel.h, doc/formulation.md): the
// default element technology.

#include <ice_impact/solver/element_technology.h>

namespace IceImpact
{
  namespace Solver
  {
    namespace
    {
      /**
       * One-point (uniform strain) hexahedra with hourglass control: the
       * kernel of element_kernel.cc, its entries the 'Element' section's
       * hourglass and bulk viscosity ones (ElementSettings).
       */
      class OnePointHexahedron : public ElementTechnology
      {
      public:
        static void
        declare_parameters(dealii::ParameterHandler &)
        {}

        KernelTotals
        internal_forces(const Material::Interface &model, const ElementSettings &settings, const double time_step,
                        const NodalView &nodal, ElementArrays &elements, const unsigned int begin,
                        const unsigned int end) const override
        {
          return compute_internal_forces(model, settings, time_step, nodal, elements, begin, end);
        }

        double
        stable_time_step(const Material::Interface &model, const NodalView &nodal, const ElementArrays &elements,
                         const unsigned int begin, const unsigned int end,
                         const bool current_configuration) const override
        {
          return Solver::stable_time_step(model, nodal, elements, begin, end, current_configuration);
        }
      };
    } // namespace
  }   // namespace Solver
} // namespace IceImpact

ICE_IMPACT_REGISTER_ELEMENT_TECHNOLOGY(IceImpact::Solver::OnePointHexahedron, "hexahedron",
                                       "one-point hexahedra with hourglass control ('Element/Hourglass "
                                       "control'; doc/formulation.md).")
