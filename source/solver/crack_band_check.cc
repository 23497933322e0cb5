#include <deal.II/base/mpi.h>

#include <ice_impact/material/crack_band.h>
#include <ice_impact/solver/crack_band_check.h>
#include <ice_impact/utilities/warnings.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace IceImpact
{
  namespace Solver
  {
    void
    warn_of_crack_band_snap_back(const std::vector<Body> &bodies, const ElementSets &sets,
                                 const ElementArrays &elements, const MPI_Comm communicator)
    {
      for (unsigned int b = 0; b < bodies.size(); ++b)
        {
          const Material::Interface &material = *bodies[b].material;
          // Every rank takes part, whether it holds elements of the body or not.
          const double fracture_energy = material.fracture_energy();
          if (!(fracture_energy > 0))
            continue;
          const Material::CrackBand band(material);
          double          counts[2] = {0, 0}; // snapping back, all
          for (const ElementSet &set : sets)
            if (set.body == b && set.technology->regularises_failure())
              for (unsigned int e = set.begin; e < set.end; ++e)
                {
                  counts[1] += 1;
                  counts[0] += elements.softening_strain[e] <= band.onset_strain();
                }
          dealii::Utilities::MPI::sum(counts, communicator, counts);
          if (counts[0] == 0)
            continue;
          std::ostringstream message;
          message << std::setprecision(3) << "body '" << bodies[b].name << "': " << static_cast<unsigned long>(counts[0]) << " of "
                  << static_cast<unsigned long>(counts[1])
                  << " elements are larger than 2 G_f K / sigma_t^2 = "
                  << 1e3 * band.largest_element(fracture_energy)
                  << " mm, the largest crack band that softens without snap-back "
                     "('Tensile failure = erode (crack band)', 'Fracture energy' = "
                  << fracture_energy
                  << " J/m^2): they fail at once when the cut-off is met, releasing more than G_f "
                     "(doc/ice_model.md, 'Crack band')";
          warn(message.str());
        }
    }
  } // namespace Solver
} // namespace IceImpact
