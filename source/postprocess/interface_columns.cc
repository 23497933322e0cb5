#include <ice_impact/postprocess/postprocessor.h>

namespace IceImpact
{
  namespace Postprocess
  {
    /**
     * Per contact interface (as LS-DYNA's SLEOUT and RCFORC): the energy it
     * stores and dissipates, its nodes in contact, the force its
     * springs put on the bodies it lists first and their mean compression.
     */
    class InterfaceColumns : public Interface
    {
    public:
      void
      evaluate(const Solver::ExplicitSolver &solver, Columns &columns) override
      {
        const std::vector<double> energy     = solver.interface_energies();
        const auto &              interfaces = solver.get_contact_interfaces();
        for (unsigned int k = 0; k < interfaces.size(); ++k)
          {
            const std::string            name   = column_suffix(interfaces[k]->name());
            const Contact::ContactReport report = solver.interface_report(k);
            columns.add("contact_energy:" + name, energy[k]);
            columns.add("contact_nodes:" + name, report.n_contact_nodes);
            columns.add("force_x:" + name, report.force[0]);
            columns.add("force_y:" + name, report.force[1]);
            columns.add("force_z:" + name, report.force[2]);
            columns.add("spring_compression:" + name, report.spring_compression);
          }
      }
    };

    ICE_IMPACT_REGISTER_POSTPROCESSOR(InterfaceColumns, "interfaces",
                                      "contact_energy, contact_nodes, force_x/y/z, spring_compression of "
                                      "each contact interface, as '<column>:<interface>'")
  } // namespace Postprocess
} // namespace IceImpact
