#pragma once

#include <cstddef>

namespace IceImpact
{
  namespace Material
  {
    /**
     * The model-specific history of a batch of material points: row q holds
     * point q's values, rows are @p stride doubles apart. A model reads and
     * writes only the first history_names().size() values of each row
     * (Interface::history_names()); the stride may be larger when one
     * store serves several models (doc/extending.md, "Material history").
     * A plain pointer and stride, so that passing a batch costs nothing.
     */
    struct HistoryView
    {
      double *     data;
      unsigned int stride;

      double *
      operator[](const unsigned int q) const
      {
        return data + static_cast<std::size_t>(q) * stride;
      }
    };
  } // namespace Material
} // namespace IceImpact
