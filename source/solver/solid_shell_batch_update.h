#pragma once

// The material update of a batch of solid shells, with the enhanced
// thickness strain that makes the thickness stress uniform through the
// thickness (doc/formulation.md, "Solid-shell element", "Thickness strain").

#include <deal.II/base/array_view.h>
#include <deal.II/base/symmetric_tensor.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_arrays.h>
#include <ice_impact/solver/solid_shell_settings.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    /**
     * The material update of up to @p batch_size solid shells whose
     * thickness points are contiguous: the model's own call for all their
     * points, then, for each element with a point that flowed plastically,
     * secant iterations with the elastic modulus M on its enhanced thickness
     * strain d_k until σ33 is uniform to 1e-6 of the stress. The elements
     * still iterating are updated together, their points gathered into one
     * call (one point per lane for a model that computes in lanes). It
     * keeps the batch's points as they were at the step's start: the
     * iterations restart from them, and the energies integrate from them.
     */
    template <unsigned int batch_size>
    class ShellBatchUpdate
    {
    public:
      ShellBatchUpdate(const Material::Interface &model, ElementArrays &elements, const SolidShellSettings &shell)
        : model(model)
        , elements(elements)
        , shell(shell)
        , M(model.p_wave_modulus())
        , stride(elements.history_stride)
      {
        saved_history.resize(static_cast<std::size_t>(max_batch_points) * stride);
        gathered_history.resize(static_cast<std::size_t>(max_batch_points) * stride);
      }

      /** Keep the points of elements [first, first + n) as they are at the step's start. */
      void
      save(const unsigned int first, const unsigned int n)
      {
        const unsigned int last = first + n - 1;
        P0                      = elements.first_point[first];
        const unsigned int P1   = elements.first_point[last] + elements.n_points[last];
        n_pts                   = P1 - P0;
        AssertThrow(n_pts == n * shell.thickness_points, dealii::ExcMessage("solid-shell points are not contiguous"));
        std::copy(elements.points.begin() + P0, elements.points.begin() + P1, saved_points);
        std::copy(elements.point_history.begin() + static_cast<std::size_t>(P0) * stride,
                  elements.point_history.begin() + static_cast<std::size_t>(P1) * stride, saved_history.begin());
      }

      /** The batch's first point (in ElementArrays::points). */
      unsigned int
      first_point() const
      {
        return P0;
      }

      /** Point @p p of the batch (counted from first_point()) as it was at the step's start. */
      const Material::PointState &
      saved(const unsigned int p) const
      {
        return saved_points[p];
      }

      /**
       * Update the batch's points with the strain @p increments (one per
       * point, from first_point(); the thickness components of yielding
       * elements are corrected in place). @p slots[b] describes element
       * first + b: whether it is active, its points' volumes point_volume[k]
       * and their sum mid_volume.
       */
      template <typename Slot>
      void
      update(const unsigned int first, const unsigned int n, dealii::SymmetricTensor<2, 3> *increments,
             const Slot *slots)
      {
        model.update_stresses(dealii::make_array_view(increments, increments + n_pts),
                              dealii::make_array_view(&elements.points[P0], &elements.points[P0] + n_pts),
                              {elements.point_history_row(P0), stride});
        if (shell.thickness_iterations > 0)
          uniform_thickness_stress(first, n, increments, slots);
      }

    private:
      /** Plastic points: σ33 is no longer linear in d_k, so secant steps make it uniform. */
      template <typename Slot>
      void
      uniform_thickness_stress(const unsigned int first, const unsigned int n,
                               dealii::SymmetricTensor<2, 3> *increments, const Slot *slots)
      {
        const unsigned int T = shell.thickness_points;
        unsigned int       iterating[batch_size], n_iterating = 0;
        for (unsigned int b = 0; b < n; ++b)
          if (slots[b].active)
            {
              const unsigned int p0      = elements.first_point[first + b] - P0;
              bool               plastic = false;
              for (unsigned int k = 0; k < T; ++k)
                plastic |= elements.points[P0 + p0 + k].equivalent_plastic_strain >
                           saved_points[p0 + k].equivalent_plastic_strain;
              if (plastic)
                iterating[n_iterating++] = b;
            }
        for (unsigned int it = 0; it < shell.thickness_iterations && n_iterating > 0; ++it)
          {
            unsigned int n_next = 0;
            for (unsigned int j = 0; j < n_iterating; ++j)
              {
                const unsigned int          b      = iterating[j];
                const unsigned int          p0     = elements.first_point[first + b] - P0;
                const Material::PointState *points = &elements.points[P0 + p0];
                double                      mean = 0, scale = 0;
                for (unsigned int k = 0; k < T; ++k)
                  {
                    mean += slots[b].point_volume[k] * points[k].stress[2][2];
                    scale = std::max(scale, points[k].stress.norm());
                  }
                mean /= slots[b].mid_volume;
                double worst = 0;
                for (unsigned int k = 0; k < T; ++k)
                  worst = std::max(worst, std::abs(points[k].stress[2][2] - mean));
                if (worst <= 1e-6 * scale)
                  continue;
                const unsigned int g0 = n_next * T;
                for (unsigned int k = 0; k < T; ++k)
                  {
                    increments[p0 + k][2][2] -= (points[k].stress[2][2] - mean) / M;
                    gathered_increments[g0 + k] = increments[p0 + k];
                    gathered_points[g0 + k]     = saved_points[p0 + k];
                  }
                std::copy_n(saved_history.begin() + static_cast<std::size_t>(p0) * stride, T * stride,
                            gathered_history.begin() + static_cast<std::size_t>(g0) * stride);
                iterating[n_next++] = b;
              }
            n_iterating = n_next;
            if (n_iterating == 0)
              break;
            const unsigned int n_gathered = n_iterating * T;
            model.update_stresses(dealii::make_array_view(gathered_increments, gathered_increments + n_gathered),
                                  dealii::make_array_view(gathered_points, gathered_points + n_gathered),
                                  {gathered_history.data(), stride});
            for (unsigned int j = 0; j < n_iterating; ++j)
              {
                const unsigned int p = elements.first_point[first + iterating[j]];
                std::copy_n(gathered_points + j * T, T, &elements.points[p]);
                std::copy_n(gathered_history.begin() + static_cast<std::size_t>(j * T) * stride, T * stride,
                            elements.point_history.begin() + static_cast<std::size_t>(p) * stride);
              }
          }
      }

      static constexpr unsigned int max_batch_points = batch_size * max_thickness_points;

      const Material::Interface &model;
      ElementArrays &            elements;
      const SolidShellSettings & shell;
      const double               M;
      const unsigned int         stride;
      /** The batch's first point and number of points. */
      unsigned int P0 = 0, n_pts = 0;
      // Buffers of the thread, not of the object: the kernel makes one
      // object per call (per element range and step), and arrays of point
      // states as members would be constructed, 86 KB, in every call.
      static inline thread_local Material::PointState          saved_points[max_batch_points];
      static inline thread_local std::vector<double>           saved_history;
      /** The points of the elements that still iterate, gathered for one material update. */
      static inline thread_local dealii::SymmetricTensor<2, 3> gathered_increments[max_batch_points];
      static inline thread_local Material::PointState          gathered_points[max_batch_points];
      static inline thread_local std::vector<double>           gathered_history;
    };
  } // namespace Solver
} // namespace IceImpact
