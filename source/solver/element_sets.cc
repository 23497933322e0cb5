#include <ice_impact/solver/element_sets.h>

#include <algorithm>
#include <limits>

namespace IceImpact
{
  namespace Solver
  {
    void
    ElementSets::append(const unsigned int e, const unsigned int part, const unsigned int body,
                        const ElementTechnology &technology, const Material::Interface &material, const bool boundary,
                        const bool junction)
    {
      if (!sets.empty() && sets.back().part == part && sets.back().boundary == boundary &&
          sets.back().junction == junction && sets.back().end == e)
        ++sets.back().end;
      else
        sets.push_back({e, e + 1, part, body, &technology, &material, boundary, junction});
    }


    void
    ElementSets::add_internal_forces(const bool boundary, const Subcycling &subcycling, const unsigned int rate,
                                     const ElementSettings &settings, const double time_step, const NodalView &nodal,
                                     ElementArrays &elements, KernelTotals &totals, EnergyAccount &energy) const
    {
      for (const ElementSet &set : sets)
        if (set.boundary == boundary && set.deformable() && subcycling.rate(set.part, set.junction) == rate)
          {
            const KernelTotals part =
              set.technology->internal_forces(*set.material, settings, time_step, nodal, elements, set.begin, set.end);
            totals.add(part);
            energy.book_part_erosion(set.part, part.eroded_internal);
          }
    }


    double
    ElementSets::stable_time_step(const ElementSettings &settings, const NodalView &nodal,
                                  const ElementArrays &elements) const
    {
      double step = std::numeric_limits<double>::infinity();
      for (const ElementSet &set : sets)
        if (set.deformable())
          step = std::min(step, set.technology->stable_time_step(*set.material, nodal, elements, set.begin, set.end,
                                                                 settings.finite_deformation));
      return step;
    }


    std::vector<double>
    ElementSets::stable_time_steps(const unsigned int n_parts, const ElementSettings &settings,
                                   const NodalView &nodal, const ElementArrays &elements) const
    {
      std::vector<double> steps(n_parts, std::numeric_limits<double>::infinity());
      for (const ElementSet &set : sets)
        if (set.deformable())
          steps[set.part] =
            std::min(steps[set.part], set.technology->stable_time_step(*set.material, nodal, elements, set.begin,
                                                                       set.end, settings.finite_deformation));
      return steps;
    }


    unsigned int
    ElementSets::n_deformable() const
    {
      unsigned int n = 0;
      for (const ElementSet &set : sets)
        if (set.deformable())
          n += set.end - set.begin;
      return n;
    }
  } // namespace Solver
} // namespace IceImpact
