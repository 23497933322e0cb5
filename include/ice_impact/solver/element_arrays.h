#pragma once

#include <deal.II/base/exceptions.h>

#include <ice_impact/material/point_history.h>
#include <ice_impact/material/point_state.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * Everything the explicit loop keeps per element (one-point hexahedra,
     * so one material point each), in arrays indexed by the element's
     * position in the rank's element list. Elements are sorted by material
     * so that each material is one contiguous range.
     */
    struct ElementArrays
    {
      /**
       * One element's entries (all but its nodes and cell), e.g. to carry
       * it to another rank or across a rebuild of the element list: a
       * fixed part of plain values and the element's history row.
       */
      struct Record
      {
        struct Fixed
        {
          Material::PointState   state;
          std::array<double, 12> hourglass{};
          double reference_volume = 0, density = 0, internal_energy = 0, hourglass_energy = 0,
                 bulk_viscosity = 0, plastic_energy = 0;
        };
        Fixed               fixed;
        std::vector<double> history;

        /** Bytes of a packed record whose history row has @p stride values. */
        static std::size_t
        packed_size(const unsigned int stride)
        {
          return sizeof(Fixed) + stride * sizeof(double);
        }

        /** Write the record to packed_size(history.size()) bytes at @p bytes. */
        void
        pack(char *bytes) const
        {
          std::memcpy(bytes, &fixed, sizeof(Fixed));
          std::memcpy(bytes + sizeof(Fixed), history.data(), history.size() * sizeof(double));
        }

        /** The record that pack() wrote with a history row of @p stride values. */
        static Record
        unpack(const char *bytes, const unsigned int stride)
        {
          Record r;
          std::memcpy(&r.fixed, bytes, sizeof(Fixed));
          r.history.resize(stride);
          std::memcpy(r.history.data(), bytes + sizeof(Fixed), stride * sizeof(double));
          return r;
        }
      };

      /** Local vector index of component 0 of each of the 8 vertices. */
      std::vector<std::array<unsigned int, 8>> nodes;
      /** The material-point state every model has (stress, plastic strain, T, ...). */
      std::vector<Material::PointState> states;
      /**
       * The models' own history (Material::Interface::history_names()):
       * element e's row starts at e * history_stride. One stride for all
       * elements, the longest row among the materials of the run; a model
       * uses the first values of its rows only.
       */
      std::vector<double> history;
      unsigned int        history_stride = 0;
      /** Flanagan-Belytschko hourglass forces Q_α (4 modes x 3 components). */
      std::vector<std::array<double, 12>> hourglass;
      /** Reference volume and density (ρ V is the element's mass). */
      std::vector<double> reference_volume;
      std::vector<double> density;
      /** Work done on the element by its stress and by hourglass forces. */
      std::vector<double> internal_energy;
      std::vector<double> hourglass_energy;
      /**
       * Dissipation of plastic flow, Σ V σ:Δεp over the steps (Δεp the
       * model's plastic strain increment), part of internal_energy; the rest
       * of internal_energy is the element's elastic energy.
       */
      std::vector<double> plastic_energy;
      /** Bulk viscosity pressure q of the last step (for its trapezoidal work). */
      std::vector<double> bulk_viscosity;
      /** Index of the element's cell in the rank's list of owned cells. */
      std::vector<unsigned int> cell_index;

      double *
      history_row(const unsigned int e)
      {
        return history.data() + static_cast<std::size_t>(e) * history_stride;
      }

      const double *
      history_row(const unsigned int e) const
      {
        return history.data() + static_cast<std::size_t>(e) * history_stride;
      }

      /** The history rows of elements [first, ...), for a model's update. */
      Material::HistoryView
      history_view(const unsigned int first)
      {
        return {history_row(first), history_stride};
      }

      Record
      record(const unsigned int e) const
      {
        return {{states[e], hourglass[e], reference_volume[e], density[e], internal_energy[e],
                 hourglass_energy[e], bulk_viscosity[e], plastic_energy[e]},
                std::vector<double>(history_row(e), history_row(e) + history_stride)};
      }

      /** Set element e from @p r, whose history row must have history_stride values. */
      void
      assign(const unsigned int e, const Record &r)
      {
        AssertDimension(r.history.size(), history_stride);
        states[e]           = r.fixed.state;
        hourglass[e]        = r.fixed.hourglass;
        reference_volume[e] = r.fixed.reference_volume;
        density[e]          = r.fixed.density;
        internal_energy[e]  = r.fixed.internal_energy;
        hourglass_energy[e] = r.fixed.hourglass_energy;
        bulk_viscosity[e]   = r.fixed.bulk_viscosity;
        plastic_energy[e]   = r.fixed.plastic_energy;
        std::copy(r.history.begin(), r.history.end(), history_row(e));
      }

      unsigned int
      size() const
      {
        return nodes.size();
      }

      /** Resize to @p n elements; set history_stride first. */
      void
      resize(const unsigned int n)
      {
        nodes.resize(n);
        states.resize(n);
        history.resize(static_cast<std::size_t>(n) * history_stride);
        hourglass.resize(n);
        reference_volume.resize(n);
        density.resize(n);
        internal_energy.resize(n);
        hourglass_energy.resize(n);
        bulk_viscosity.resize(n);
        plastic_energy.resize(n);
        cell_index.resize(n);
      }
    };
  } // namespace Solver
} // namespace IceImpact
