#pragma once

#include <ice_impact/solver/element_arrays.h>

#include <cstring>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The bytes one cell carries wherever the run's state leaves memory:
     * the checkpoint's cells.data and the migration of cells between ranks
     * when the partition is rebalanced. Both use this one layout, so a state
     * added to ElementArrays::Record travels through both:
     *
     *   a flag (CellRecord::Kind), the element's Record (packed, room for
     *   the run's most thickness points), and the values of the nodal
     *   fields at the cell's 8 vertices (vertex-major, n_values each).
     */
    class CellRecord
    {
    public:
      enum Kind : char
      {
        /** A cell without an element or DoFs: the flag only. */
        empty = 0,
        /** A cell with an element. */
        element = 1,
        /** An eroded cell that keeps its DoFs until compaction: nodal values, no element. */
        departed = 2
      };

      /**
       * The layout for element history rows of @p history_stride values, at
       * most @p max_points thickness points and @p n_values nodal values per
       * vertex.
       */
      CellRecord(const unsigned int history_stride, const unsigned int max_points, const unsigned int n_values)
        : stride(history_stride)
        , element_size(ElementArrays::Record::packed_size(history_stride, max_points))
        , n_values(n_values)
      {}

      /** Bytes of one cell's record. */
      std::size_t
      size() const
      {
        return 1 + element_size + 8 * n_values * sizeof(double);
      }

      /** Nodal values per vertex. */
      unsigned int
      values_per_vertex() const
      {
        return n_values;
      }

      static Kind
      kind(const char *bytes)
      {
        return static_cast<Kind>(bytes[0]);
      }

      /** Write a cell's flag and, for an element, its record; the nodal values go to nodal_values(). */
      void
      write(char *bytes, const Kind kind, const ElementArrays::Record *record = nullptr) const
      {
        bytes[0] = kind;
        if (kind == element)
          record->pack(bytes + 1);
      }

      ElementArrays::Record
      element_record(const char *bytes) const
      {
        return ElementArrays::Record::unpack(bytes + 1, stride);
      }

      /** Value j of vertex v is entry v n_values + j. */
      double *
      nodal_values(char *bytes) const
      {
        return reinterpret_cast<double *>(bytes + 1 + element_size);
      }

      const double *
      nodal_values(const char *bytes) const
      {
        return reinterpret_cast<const double *>(bytes + 1 + element_size);
      }

    private:
      unsigned int stride;
      std::size_t  element_size;
      unsigned int n_values;
    };
  } // namespace Solver
} // namespace IceImpact
