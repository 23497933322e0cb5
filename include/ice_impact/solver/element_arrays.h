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
     * Everything the explicit loop keeps per element, in arrays indexed by
     * the element's position in the rank's element list. Elements are
     * sorted by material so that each material is one contiguous range.
     * A one-point hexahedron has one material point, its entry in
     * `states`; an element technology with several stress points
     * (ElementTechnology::points_per_element(): the solid shell's thickness
     * points, the fully integrated hexahedron's Gauss points) has in
     * addition its points, each with its own state and history row, in
     * `points` (its entry in `states` is then their volume average, for
     * failure, output and erosion bookkeeping).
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
          std::array<double, 3> pair_mass{};
          /** Tensile damage d of an element fading at crack speed (see fade). */
          double fade = 0;
          /** The non-local failure measures of the last update (see nonlocal_pressure). */
          double nonlocal_pressure = 0, nonlocal_strain = 0;
          /** Stress points of the element (ElementTechnology::points_per_element()). */
          unsigned int n_points = 0;
        };
        Fixed               fixed;
        std::vector<double> history;
        /** The stress points' states and their history rows. */
        std::vector<Material::PointState> points;
        std::vector<double>               point_history;

        /**
         * Bytes of a packed record whose history rows have @p stride values
         * and which has room for @p max_points stress points (the most
         * any element of the run has, ElementArrays::max_points): one size
         * for every element of a run.
         */
        static std::size_t
        packed_size(const unsigned int stride, const unsigned int max_points = 0)
        {
          return sizeof(Fixed) + stride * sizeof(double) +
                 max_points * (sizeof(Material::PointState) + stride * sizeof(double));
        }

        /** Write the record to packed_size(history.size(), max_points) bytes at @p bytes. */
        void
        pack(char *bytes) const
        {
          const std::size_t stride = history.size();
          AssertDimension(points.size(), fixed.n_points);
          AssertDimension(point_history.size(), points.size() * stride);
          std::memcpy(bytes, &fixed, sizeof(Fixed));
          bytes += sizeof(Fixed);
          std::memcpy(bytes, history.data(), stride * sizeof(double));
          bytes += stride * sizeof(double);
          if (!points.empty())
            {
              std::memcpy(bytes, points.data(), points.size() * sizeof(Material::PointState));
              bytes += points.size() * sizeof(Material::PointState);
              std::memcpy(bytes, point_history.data(), point_history.size() * sizeof(double));
            }
        }

        /** The record that pack() wrote with history rows of @p stride values. */
        static Record
        unpack(const char *bytes, const unsigned int stride)
        {
          Record r;
          std::memcpy(&r.fixed, bytes, sizeof(Fixed));
          bytes += sizeof(Fixed);
          r.history.resize(stride);
          std::memcpy(r.history.data(), bytes, stride * sizeof(double));
          bytes += stride * sizeof(double);
          r.points.resize(r.fixed.n_points);
          r.point_history.resize(static_cast<std::size_t>(r.fixed.n_points) * stride);
          if (r.fixed.n_points > 0)
            {
              std::memcpy(r.points.data(), bytes, r.points.size() * sizeof(Material::PointState));
              bytes += r.points.size() * sizeof(Material::PointState);
              std::memcpy(r.point_history.data(), bytes, r.point_history.size() * sizeof(double));
            }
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
      /**
       * Factor ≤ 1 on the element's stable time step l / c for the
       * coupled stretch modes of directions no neighbour holds
       * (stable_step_factor()); 1 in a mesh. Set from the current
       * neighbours whenever the element list is built.
       */
      std::vector<double> step_factor;
      /**
       * Tensile failure at crack speed (doc/ice_model.md, "Tensile failure
       * at crack speed"): the damage d in [0, 1) of an element whose tensile
       * criterion has held (0: intact), which grows by fade_rate Δt each
       * step; the element erodes when it reaches 1. fade_rate = v_c / h_e,
       * the crack speed of the element's material over its size h_e = V^(1/3)
       * (0: the material erodes at once). Set whenever the element list is
       * built.
       */
      std::vector<double> fade;
      std::vector<double> fade_rate;
      /**
       * Crack band (doc/ice_model.md, "Crack band"): the volumetric strain
       * 2 G_f / (σ_t h_e) at which the tensile mean stress of the element
       * has softened to zero (0: no crack band). Set whenever the element
       * list is built.
       */
      std::vector<double> softening_strain;
      /**
       * h_e / h_ref of a size-regularised strain criterion (doc/ice_model.md,
       * "Size-regularised strain criterion"), by which the failure strain
       * measure is scaled; 1 without one. Set whenever the element list is
       * built.
       */
      std::vector<double> failure_strain_scale;
      /**
       * The element pressure and failure strain measure (scaled by
       * failure_strain_scale) averaged over the non-local length of the
       * material (nonlocal_average.h), from the states at the start of the
       * step of the last update (every 'Erosion/Nonlocal interval' steps);
       * read by the failure criterion.
       */
      std::vector<double> nonlocal_pressure;
      std::vector<double> nonlocal_strain;
      /**
       * Selective mass scaling of a solid-shell element: the mass β added
       * to the relative motion of each node pair across its local direction
       * ξ, η, ζ (selective_mass_scaling.h); 0 for hexahedra and for the
       * directions that are not scaled.
       */
      std::vector<std::array<double, 3>> pair_mass;
      /**
       * Stress points: element e owns points [first_point[e],
       * first_point[e] + n_points[e]) of `points`, with history rows of
       * history_stride values in point_history. Points are appended in the
       * order add_points() or assign() is called, so elements set up in
       * order have their points contiguous (the kernel relies on it).
       */
      std::vector<unsigned int>         first_point;
      std::vector<unsigned int>         n_points;
      std::vector<Material::PointState> points;
      std::vector<double>               point_history;
      /** The most stress points any element of the run has (sizes a Record). */
      unsigned int max_points = 0;

      double *
      point_history_row(const unsigned int point)
      {
        return point_history.data() + static_cast<std::size_t>(point) * history_stride;
      }

      /** Give element e (which has none yet) @p count zeroed stress points. */
      void
      add_points(const unsigned int e, const unsigned int count)
      {
        Assert(n_points[e] == 0, dealii::ExcMessage("element already has its points"));
        first_point[e] = points.size();
        n_points[e]    = count;
        points.resize(points.size() + count);
        point_history.resize(points.size() * static_cast<std::size_t>(history_stride), 0.);
      }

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
        Record r{{states[e], hourglass[e], reference_volume[e], density[e], internal_energy[e],
                  hourglass_energy[e], bulk_viscosity[e], plastic_energy[e], pair_mass[e], fade[e],
                  nonlocal_pressure[e], nonlocal_strain[e], n_points[e]},
                 std::vector<double>(history_row(e), history_row(e) + history_stride),
                 {},
                 {}};
        const auto first = points.begin() + first_point[e];
        r.points.assign(first, first + n_points[e]);
        const auto rows = point_history.begin() + static_cast<std::size_t>(first_point[e]) * history_stride;
        r.point_history.assign(rows, rows + static_cast<std::size_t>(n_points[e]) * history_stride);
        return r;
      }

      /**
       * Set element e from @p r, whose history rows must have history_stride
       * values. An element without points yet gets the record's points
       * appended (see first_point).
       */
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
        pair_mass[e]        = r.fixed.pair_mass;
        fade[e]             = r.fixed.fade;
        nonlocal_pressure[e] = r.fixed.nonlocal_pressure;
        nonlocal_strain[e]   = r.fixed.nonlocal_strain;
        std::copy(r.history.begin(), r.history.end(), history_row(e));
        if (r.fixed.n_points > 0)
          {
            if (n_points[e] == 0)
              add_points(e, r.fixed.n_points);
            AssertDimension(n_points[e], r.fixed.n_points);
            AssertDimension(r.point_history.size(), r.points.size() * history_stride);
            std::copy(r.points.begin(), r.points.end(), points.begin() + first_point[e]);
            std::copy(r.point_history.begin(), r.point_history.end(),
                      point_history.begin() + static_cast<std::size_t>(first_point[e]) * history_stride);
          }
      }

      unsigned int
      size() const
      {
        return nodes.size();
      }

      /**
       * Resize to @p n elements; set history_stride first. New elements have
       * no stress points (add_points()).
       */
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
        step_factor.resize(n, 1.);
        fade.resize(n, 0.);
        fade_rate.resize(n, 0.);
        softening_strain.resize(n, 0.);
        failure_strain_scale.resize(n, 1.);
        nonlocal_pressure.resize(n, 0.);
        nonlocal_strain.resize(n, 0.);
        pair_mass.resize(n);
        first_point.resize(n);
        n_points.resize(n);
        if (n == 0)
          {
            points.clear();
            point_history.clear();
          }
      }

      /** Bytes held by the arrays (their capacity), every array resize() sizes and the points. */
      std::size_t
      memory_consumption() const
      {
        const auto bytes = [](const auto &v) { return v.capacity() * sizeof(v[0]); };
        return bytes(nodes) + bytes(states) + bytes(history) + bytes(hourglass) + bytes(reference_volume) +
               bytes(density) + bytes(internal_energy) + bytes(hourglass_energy) + bytes(bulk_viscosity) +
               bytes(plastic_energy) + bytes(cell_index) + bytes(step_factor) + bytes(fade) + bytes(fade_rate) +
               bytes(softening_strain) + bytes(failure_strain_scale) + bytes(nonlocal_pressure) +
               bytes(nonlocal_strain) + bytes(pair_mass) + bytes(first_point) + bytes(n_points) + bytes(points) +
               bytes(point_history);
      }
    };
  } // namespace Solver
} // namespace IceImpact
