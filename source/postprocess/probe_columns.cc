#include <ice_impact/postprocess/postprocessor.h>

namespace IceImpact
{
  namespace Postprocess
  {
    /**
     * The displacement and velocity of each probe of 'Output/Probes' (as
     * LS-DYNA's NODOUT), mass-weighted over its nodes that still belong to
     * elements.
     */
    class ProbeColumns : public Interface
    {
    public:
      void
      evaluate(const Solver::ExplicitSolver &solver, Columns &columns) override
      {
        for (const Solver::ProbeMotion &p : solver.probe_motions())
          {
            for (unsigned int c = 0; c < 3; ++c)
              columns.add(std::string("u") + "xyz"[c] + ":" + p.name, p.displacement[c]);
            for (unsigned int c = 0; c < 3; ++c)
              columns.add(std::string("v") + "xyz"[c] + ":" + p.name, p.velocity[c]);
          }
      }
    };

    ICE_IMPACT_REGISTER_POSTPROCESSOR(ProbeColumns, "probes",
                                      "ux, uy, uz [m] and vx, vy, vz [m/s] of each probe of "
                                      "'Output/Probes', as '<column>:<probe>'")
  } // namespace Postprocess
} // namespace IceImpact
