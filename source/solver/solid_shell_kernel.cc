#include <ice_impact/material/elastic_material.h>
#include <ice_impact/solver/hexahedron.h>
#include <ice_impact/solver/solid_shell_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace IceImpact
{
  namespace Solver
  {
    namespace
    {
      using dealii::SymmetricTensor;

      /** Elements handled together: one virtual material call per batch. */
      constexpr unsigned int batch_size = 32;
      /** Stored hourglass measures (doc/formulation.md, "Solid-shell element"). */
      constexpr unsigned int n_hourglass = 7;

      double
      norm(const double (&v)[3])
      {
        return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      }

      /**
       * The corotational frame of the element with modal coordinates @p a:
       * e3 normal to the mid-surface (a1 x a2), e1 and e2 at ±45° to the
       * bisector of a1 and a2, so that the frame does not depend on which
       * in-plane axis is first and follows the element's mean in-plane
       * rotation (rows of @p Q are e1, e2, e3).
       */
      void
      local_frame(const double (&a)[8][3], double (&Q)[3][3])
      {
        double n[3] = {0, 0, 0};
        Hexahedron::cross(a[1], a[2], 1., n);
        const double nn = norm(n);
        double       c[3];
        const double l1 = norm(a[1]), l2 = norm(a[2]);
        for (unsigned int i = 0; i < 3; ++i)
          {
            n[i] /= nn;
            c[i] = a[1][i] / l1 + a[2][i] / l2;
          }
        const double cn = c[0] * n[0] + c[1] * n[1] + c[2] * n[2];
        for (unsigned int i = 0; i < 3; ++i)
          c[i] -= cn * n[i];
        const double lc = norm(c);
        for (unsigned int i = 0; i < 3; ++i)
          c[i] /= lc;
        double d[3] = {0, 0, 0};
        Hexahedron::cross(n, c, 1., d);
        for (unsigned int i = 0; i < 3; ++i)
          {
            Q[0][i] = (c[i] - d[i]) * M_SQRT1_2;
            Q[1][i] = (c[i] + d[i]) * M_SQRT1_2;
            Q[2][i] = n[i];
          }
      }

      /** out_p = Q in_p for each mode (global to local components). */
      void
      to_local(const double (&Q)[3][3], const double (&in)[8][3], double (&out)[8][3])
      {
        for (unsigned int p = 0; p < 8; ++p)
          for (unsigned int i = 0; i < 3; ++i)
            out[p][i] = Q[i][0] * in[p][0] + Q[i][1] * in[p][1] + Q[i][2] * in[p][2];
      }

      /**
       * Jacobian J_ij = ∂x_i/∂ξ_j at (0, 0, ζ) of the local modes @p a:
       * columns a1 + ζ a5, a2 + ζ a6, a4. Returns det J and J⁻¹.
       */
      double
      jacobian_inverse(const double (&a)[8][3], const double zeta, double (&Ji)[3][3])
      {
        double J[3][3];
        for (unsigned int i = 0; i < 3; ++i)
          {
            J[i][0] = a[1][i] + zeta * a[5][i];
            J[i][1] = a[2][i] + zeta * a[6][i];
            J[i][2] = a[4][i];
          }
        const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                           J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        const double r = 1. / det;
        Ji[0][0]       = r * (J[1][1] * J[2][2] - J[1][2] * J[2][1]);
        Ji[0][1]       = r * (J[0][2] * J[2][1] - J[0][1] * J[2][2]);
        Ji[0][2]       = r * (J[0][1] * J[1][2] - J[0][2] * J[1][1]);
        Ji[1][0]       = r * (J[1][2] * J[2][0] - J[1][0] * J[2][2]);
        Ji[1][1]       = r * (J[0][0] * J[2][2] - J[0][2] * J[2][0]);
        Ji[1][2]       = r * (J[0][2] * J[1][0] - J[0][0] * J[1][2]);
        Ji[2][0]       = r * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        Ji[2][1]       = r * (J[0][1] * J[2][0] - J[0][0] * J[2][1]);
        Ji[2][2]       = r * (J[0][0] * J[1][1] - J[0][1] * J[1][0]);
        return det;
      }

      /** The modes whose derivative does not vanish at (0, 0, ζ), and which column they feed. */
      constexpr unsigned int linear_mode[3] = {1, 2, 4};

      /**
       * Hourglass-mode parts orthogonal to every linear field:
       * q_p = ũ_p - L0 a_p for p = 3, 5, 6, 7 (L0 the gradient at the
       * centre), as in Flanagan & Belytschko (1981); q[0..3] = q3, q5, q6, q7.
       */
      void
      orthogonal_modes(const double (&du)[8][3], const double (&a)[8][3], const double (&J0i)[3][3],
                       double (&q)[4][3])
      {
        constexpr unsigned int modes[4] = {3, 5, 6, 7};
        for (unsigned int m = 0; m < 4; ++m)
          {
            const unsigned int p = modes[m];
            // (J0⁻¹ a_p)_c: how much of mode p the linear field of column c explains.
            double s[3];
            for (unsigned int c = 0; c < 3; ++c)
              s[c] = J0i[c][0] * a[p][0] + J0i[c][1] * a[p][1] + J0i[c][2] * a[p][2];
            for (unsigned int i = 0; i < 3; ++i)
              q[m][i] = du[p][i] - (du[1][i] * s[0] + du[2][i] * s[1] + du[4][i] * s[2]);
          }
      }

      /**
       * The seven hourglass measures from the orthogonal modes @p q and the
       * half lengths A, B (in-plane) and H (thickness): in-plane ξη and ξηζ
       * modes of u1 and u2; the linear variation of the transverse shear
       * strains, B ∂γ13/∂y = q6_1/H + q3_3/A and A ∂γ23/∂x = q5_2/H + q3_3/B,
       * which vanishes for a twisted plate (w = xy with its normal
       * rotations) and so does not stiffen twist; and the ξηζ mode of u3.
       */
      void
      hourglass_measures(const double (&q)[4][3], const double A, const double B, const double H,
                         double (&h)[n_hourglass])
      {
        h[0] = q[0][0];
        h[1] = q[0][1];
        h[2] = q[3][0];
        h[3] = q[3][1];
        h[4] = q[2][0] / H + q[0][2] / A;
        h[5] = q[1][1] / H + q[0][2] / B;
        h[6] = q[3][2];
      }

      struct Scratch
      {
        bool   active;
        double mid_volume;
        double point_volume[max_thickness_points];
        double hourglass_increment[n_hourglass];
        double hourglass_stiffness[n_hourglass];
        double end_modes[8][3];
        double bulk_viscosity;
        double volumetric_increment;
      };

      /** σ : ε with both in local components. */
      double
      contract(const SymmetricTensor<2, 3> &a, const SymmetricTensor<2, 3> &b)
      {
        return a * b;
      }
    } // namespace


    namespace SolidShell
    {
      std::array<unsigned int, 8>
      thickness_order(const double (&X)[8][3])
      {
        double a[8][3];
        Hexahedron::to_modes(X, a);
        const double l[3] = {norm(a[1]), norm(a[2]), norm(a[4])};
        const unsigned int thin = std::min_element(l, l + 3) - l;
        std::array<unsigned int, 8> order;
        for (unsigned int v = 0; v < 8; ++v)
          {
            const unsigned int b0 = v & 1, b1 = (v >> 1) & 1, b2 = (v >> 2) & 1;
            // New axes (ξ', η', ζ') = cyclic shift of the old ones ending in the thin one.
            if (thin == 2)
              order[v] = v;
            else if (thin == 0) // (η, ζ, ξ)
              order[v] = b2 | (b0 << 1) | (b1 << 2);
            else // (ζ, ξ, η)
              order[v] = b1 | (b2 << 1) | (b0 << 2);
          }
        return order;
      }


      void
      gauss_rule(const unsigned int n, double *points, double *weights)
      {
        // Golub-Welsch would do; Newton on the Legendre polynomial is shorter.
        for (unsigned int k = 0; k < n; ++k)
          {
            double x = -std::cos(M_PI * (k + 0.75) / (n + 0.5));
            double dp = 1;
            for (unsigned int it = 0; it < 100; ++it)
              {
                double p0 = 1, p1 = x;
                for (unsigned int j = 2; j <= n; ++j)
                  {
                    const double p2 = ((2 * j - 1) * x * p1 - (j - 1) * p0) / j;
                    p0              = p1;
                    p1              = p2;
                  }
                const double pn = n == 0 ? 1 : (n == 1 ? x : p1);
                const double pm = n == 1 ? 1 : p0;
                dp              = n * (x * pn - pm) / (x * x - 1);
                const double dx = pn / dp;
                x -= dx;
                if (std::abs(dx) < 1e-16)
                  break;
              }
            points[k]  = x;
            weights[k] = 2 / ((1 - x * x) * dp * dp);
          }
      }


      Lengths
      lengths(const double (&X)[8][3], const double minimum_in_plane)
      {
        double a[8][3], g[8][3];
        Hexahedron::to_modes(X, a);
        Lengths l;
        l.volume = Hexahedron::volume_gradient(a, g);
        // |∂V/∂a_p| is twice the mid-section normal to p (hexahedron.h).
        const unsigned int modes[3] = {1, 2, 4};
        for (unsigned int d = 0; d < 3; ++d)
          l.across[d] = 2 * l.volume / norm(g[modes[d]]);
        const double longest = *std::max_element(l.across.begin(), l.across.end());
        l.in_plane           = longest;
        for (const double length : l.across)
          if (length >= 0.5 * longest)
            l.in_plane = std::min(l.in_plane, length);
        l.in_plane = std::max(l.in_plane, minimum_in_plane);
        return l;
      }


      std::array<double, 3>
      pair_mass(const double (&X)[8][3], const double density, const double ratio,
                const double minimum_in_plane)
      {
        // Modes that vary across d have the modal mass ρV (lumped) plus
        // 16 β_d: their frequencies drop by sqrt(1 + 16 β_d / ρV). The
        // stiffest, the stretch across d, has ω = 2c / l_d; the in-plane
        // modes reach 2c / l_s. So 1 + 16 β_d / ρV = (ratio l_s / l_d)².
        const Lengths         l = lengths(X, minimum_in_plane);
        std::array<double, 3> beta{};
        for (unsigned int d = 0; d < 3; ++d)
          if (l.across[d] < l.in_plane)
            {
              const double r = ratio * l.in_plane / l.across[d];
              beta[d]        = std::max(0., density * l.volume * (r * r - 1) / 16.);
            }
        return beta;
      }
    } // namespace SolidShell


    KernelTotals
    compute_solid_shell_forces(const Material::Interface &model,
                               const ElementSettings &    settings,
                               const double               dt,
                               const NodalView &          nodal,
                               ElementArrays &            elements,
                               const unsigned int         begin,
                               const unsigned int         end)
    {
      KernelTotals totals;
      const auto * elastic_model = dynamic_cast<const Material::ElasticMaterial *>(&model);
      AssertThrow(elastic_model != nullptr,
                  dealii::ExcMessage("the solid-shell element needs a material model with "
                                     "isotropic elasticity"));
      const Material::ElasticConstants &elastic = elastic_model->elastic_constants();
      const double M = elastic.p_wave_modulus, lambda = elastic.lame_lambda, G = elastic.shear_modulus;
      const double E_plane = elastic.youngs_modulus / (1 - elastic.poissons_ratio * elastic.poissons_ratio);
      const bool   finite  = settings.finite_deformation;
      const SolidShellSettings &shell = settings.solid_shell;
      const unsigned int        stride = elements.history_stride;

      double zeta[max_thickness_points], weight[max_thickness_points];
      SolidShell::gauss_rule(shell.thickness_points, zeta, weight);

      constexpr unsigned int                 max_batch_points = batch_size * max_thickness_points;
      Scratch                                scratch[batch_size];
      SymmetricTensor<2, 3>                  increments[max_batch_points];
      Material::PointState                   saved[max_batch_points];
      static thread_local std::vector<double> saved_history;
      saved_history.resize(static_cast<std::size_t>(max_batch_points) * stride);

      for (unsigned int first = begin; first < end; first += batch_size)
        {
          const unsigned int n     = std::min(batch_size, end - first);
          const unsigned int last  = first + n - 1;
          const unsigned int P0    = elements.first_point[first];
          const unsigned int P1    = elements.first_point[last] + elements.n_points[last];
          const unsigned int n_pts = P1 - P0;
          AssertThrow(n_pts == n * shell.thickness_points,
                      dealii::ExcMessage("solid-shell points are not contiguous"));
          std::copy(elements.points.begin() + P0, elements.points.begin() + P1, saved);
          std::copy(elements.point_history.begin() + static_cast<std::size_t>(P0) * stride,
                    elements.point_history.begin() + static_cast<std::size_t>(P1) * stride,
                    saved_history.begin());

          // Stage 1: kinematics on the mid-step configuration, local frame.
          for (unsigned int b = 0; b < n; ++b)
            {
              const unsigned int e  = first + b;
              const unsigned int p0 = elements.first_point[e] - P0;
              Scratch &          s  = scratch[b];
              s.active              = !elements.states[e].failed;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                increments[p0 + k] = SymmetricTensor<2, 3>();
              if (!s.active)
                continue;

              double X[8][3], du[8][3], x_mid[8][3];
              gather(nodal.reference_position, elements.nodes[e], X);
              gather(nodal.velocity, elements.nodes[e], du);
              double u[8][3] = {};
              if (finite)
                gather(nodal.displacement, elements.nodes[e], u);
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    du[I][c] *= dt;
                    x_mid[I][c] = finite ? X[I][c] + u[I][c] - 0.5 * du[I][c] : X[I][c];
                  }
              double a_mid[8][3], du_modes[8][3];
              Hexahedron::to_modes(x_mid, a_mid);
              Hexahedron::to_modes(du, du_modes);
              for (unsigned int p = 0; p < 8; ++p)
                for (unsigned int c = 0; c < 3; ++c)
                  s.end_modes[p][c] = finite ? a_mid[p][c] + 0.5 * du_modes[p][c] : a_mid[p][c];

              double Q[3][3], a[8][3], v[8][3];
              local_frame(a_mid, Q);
              to_local(Q, a_mid, a);
              to_local(Q, du_modes, v);

              // Velocity gradient at each thickness point (0, 0, ζ_k):
              // L = [ũ1 + ζ ũ5, ũ2 + ζ ũ6, ũ4] J⁻¹; the ζ terms carry bending.
              s.mid_volume            = 0;
              s.volumetric_increment  = 0;
              double sigma33_sum      = 0;
              bool   inverted         = false;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                {
                  double       Ji[3][3];
                  const double det = jacobian_inverse(a, zeta[k], Ji);
                  if (!(det > 0))
                    inverted = true;
                  const double dV      = 4 * weight[k] * det;
                  s.point_volume[k]    = dV;
                  s.mid_volume += dV;
                  double L[3][3];
                  for (unsigned int i = 0; i < 3; ++i)
                    {
                      const double col[3] = {v[1][i] + zeta[k] * v[5][i], v[2][i] + zeta[k] * v[6][i],
                                             v[4][i]};
                      for (unsigned int j = 0; j < 3; ++j)
                        L[i][j] = col[0] * Ji[0][j] + col[1] * Ji[1][j] + col[2] * Ji[2][j];
                    }
                  SymmetricTensor<2, 3> &de = increments[p0 + k];
                  for (unsigned int i = 0; i < 3; ++i)
                    for (unsigned int j = i; j < 3; ++j)
                      de[i][j] = 0.5 * (L[i][j] + L[j][i]);
                  s.volumetric_increment += dV * dealii::trace(de);
                  // Elastic trial thickness stress, for the enhanced strain below.
                  sigma33_sum += dV * (saved[p0 + k].stress[2][2] + lambda * dealii::trace(de) +
                                       2 * G * de[2][2]);
                }
              if (inverted || !(s.mid_volume > 0))
                {
                  if (totals.inverted_element < 0)
                    totals.inverted_element = e;
                  s.active = false;
                  for (unsigned int k = 0; k < shell.thickness_points; ++k)
                    increments[p0 + k] = SymmetricTensor<2, 3>();
                  continue;
                }
              s.volumetric_increment /= s.mid_volume;
              // Enhanced thickness strain: Δε33 += d_k with Σ dV_k d_k = 0,
              // chosen so that the thickness stress is uniform through the
              // thickness (its mean is set by the element's thickness
              // stretch): exact for an elastic step, d_k = (σ̄33 - σ33_k)/M.
              const double mean33 = sigma33_sum / s.mid_volume;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                {
                  SymmetricTensor<2, 3> &de = increments[p0 + k];
                  const double trial = saved[p0 + k].stress[2][2] + lambda * dealii::trace(de) +
                                       2 * G * de[2][2];
                  de[2][2] += (mean33 - trial) / M;
                }

              // Hourglass increments and stiffnesses (physical, rectangle).
              double J0i[3][3], q[4][3];
              jacobian_inverse(a, 0., J0i);
              orthogonal_modes(v, a, J0i, q);
              const double A = norm(a[1]), B = norm(a[2]), H = norm(a[4]);
              hourglass_measures(q, A, B, H, s.hourglass_increment);
              const double V = shell.hourglass_scale * s.mid_volume;
              s.hourglass_stiffness[0] = V * E_plane / (3 * A * A);
              s.hourglass_stiffness[1] = V * E_plane / (3 * B * B);
              s.hourglass_stiffness[2] = V * E_plane / (9 * A * A);
              s.hourglass_stiffness[3] = V * E_plane / (9 * B * B);
              s.hourglass_stiffness[4] = V * G / 3;
              s.hourglass_stiffness[5] = V * G / 3;
              s.hourglass_stiffness[6] = V * M / (9 * H * H);

              // Bulk viscosity from the mean volumetric rate, with the
              // thickness as length (as the hexahedron, element_kernel.cc).
              s.bulk_viscosity  = 0;
              const double rate = s.volumetric_increment / dt;
              if (settings.bulk_viscosity && rate < 0)
                {
                  const double rho = elements.density[e] * elements.reference_volume[e] / s.mid_volume;
                  const double l   = 2 * H;
                  const double c   = std::sqrt(M / rho);
                  s.bulk_viscosity = rho * l *
                                     (settings.bulk_viscosity_quadratic * l * rate * rate -
                                      settings.bulk_viscosity_linear * c * rate);
                }
            }

          // Stage 2: the material update at every thickness point, one call.
          const auto start = std::chrono::steady_clock::now();
          model.update_stresses(dealii::make_array_view(increments, increments + n_pts),
                                dealii::make_array_view(&elements.points[P0], &elements.points[P0] + n_pts),
                                {elements.point_history_row(P0), stride});
          // Plastic points: the thickness stress is no longer linear in d_k;
          // secant iterations with the elastic modulus make it uniform.
          for (unsigned int b = 0; b < n; ++b)
            {
              const unsigned int e  = first + b;
              const unsigned int p0 = elements.first_point[e] - P0;
              if (!scratch[b].active || shell.thickness_iterations == 0)
                continue;
              Material::PointState *points = &elements.points[P0 + p0];
              bool                  plastic = false;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                plastic |= points[k].equivalent_plastic_strain > saved[p0 + k].equivalent_plastic_strain;
              if (!plastic)
                continue;
              for (unsigned int it = 0; it < shell.thickness_iterations; ++it)
                {
                  double mean = 0, scale = 0;
                  for (unsigned int k = 0; k < shell.thickness_points; ++k)
                    {
                      mean += scratch[b].point_volume[k] * points[k].stress[2][2];
                      scale = std::max(scale, points[k].stress.norm());
                    }
                  mean /= scratch[b].mid_volume;
                  double worst = 0;
                  for (unsigned int k = 0; k < shell.thickness_points; ++k)
                    worst = std::max(worst, std::abs(points[k].stress[2][2] - mean));
                  if (worst <= 1e-6 * scale)
                    break;
                  for (unsigned int k = 0; k < shell.thickness_points; ++k)
                    {
                      increments[p0 + k][2][2] -= (points[k].stress[2][2] - mean) / M;
                      points[k] = saved[p0 + k];
                    }
                  std::copy(saved_history.begin() + static_cast<std::size_t>(p0) * stride,
                            saved_history.begin() +
                              static_cast<std::size_t>(p0 + shell.thickness_points) * stride,
                            elements.point_history.begin() + static_cast<std::size_t>(P0 + p0) * stride);
                  model.update_stresses(
                    dealii::make_array_view(increments + p0, increments + p0 + shell.thickness_points),
                    dealii::make_array_view(points, points + shell.thickness_points),
                    {elements.point_history_row(P0 + p0), stride});
                }
            }
          totals.material_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

          // Stage 3: failure, hourglass forces, nodal forces, energies.
          for (unsigned int b = 0; b < n; ++b)
            {
              const unsigned int    e      = first + b;
              const unsigned int    p0     = elements.first_point[e] - P0;
              Scratch &             s      = scratch[b];
              Material::PointState &state  = elements.states[e];
              Material::PointState *points = &elements.points[P0 + p0];
              if (!s.active)
                continue;

              // Thickness means (local frame) for failure and output.
              SymmetricTensor<2, 3> mean_stress, mean_plastic_strain;
              double                mean_eq = 0, mean_measure = 0, stress_work = 0, plastic_work = 0;
              bool                  point_fails = false;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                {
                  const double w = s.point_volume[k] / s.mid_volume;
                  mean_stress += w * points[k].stress;
                  mean_plastic_strain += w * points[k].plastic_strain;
                  mean_eq += w * points[k].equivalent_plastic_strain;
                  const double measure = model.failure_strain_measure(points[k]);
                  mean_measure += w * measure;
                  if (!model.evaluates_failure_at_mean())
                    point_fails |= model.failure_mode(Material::pressure(points[k].stress), measure) !=
                                   Material::FailureMode::none;
                }
              const Material::FailureMode failure =
                model.evaluates_failure_at_mean() ?
                  model.failure_mode(Material::pressure(mean_stress), mean_measure) :
                  (point_fails ? Material::FailureMode::plastic_strain : Material::FailureMode::none);
              const bool fails = failure != Material::FailureMode::none;

              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                {
                  stress_work +=
                    s.point_volume[k] * 0.5 *
                    contract(saved[p0 + k].stress + (fails ? SymmetricTensor<2, 3>() : points[k].stress),
                             increments[p0 + k]);
                  plastic_work += s.point_volume[k] *
                                  contract(points[k].stress,
                                           points[k].plastic_strain - saved[p0 + k].plastic_strain);
                }
              elements.internal_energy[e] += stress_work;
              elements.plastic_energy[e] += plastic_work;

              // Hourglass measures' resultants, kept in the corotational frame.
              auto & stored         = elements.hourglass[e];
              double hourglass_work = 0;
              double Qh[n_hourglass];
              for (unsigned int m = 0; m < n_hourglass; ++m)
                {
                  Qh[m] = fails ? 0. : stored[m] + s.hourglass_stiffness[m] * s.hourglass_increment[m];
                  hourglass_work += 0.5 * (stored[m] + Qh[m]) * s.hourglass_increment[m];
                  stored[m] = Qh[m];
                }
              const double q_new     = fails ? 0. : s.bulk_viscosity;
              const double bulk_work = -0.5 * (elements.bulk_viscosity[e] + q_new) *
                                       s.volumetric_increment * s.mid_volume;
              elements.bulk_viscosity[e] = q_new;
              elements.hourglass_energy[e] += hourglass_work;
              totals.hourglass_work += hourglass_work;
              totals.bulk_viscosity_work += bulk_work;

              if (fails)
                {
                  totals.failed_in_tension += failure == Material::FailureMode::tension;
                  state.failed = true;
                  state.stress = SymmetricTensor<2, 3>();
                  for (unsigned int k = 0; k < shell.thickness_points; ++k)
                    {
                      points[k].failed = true;
                      points[k].stress = SymmetricTensor<2, 3>();
                    }
                  totals.eroded_internal += elements.internal_energy[e] + elements.hourglass_energy[e];
                  totals.hourglass_work -= elements.hourglass_energy[e];
                  elements.internal_energy[e]  = 0;
                  elements.hourglass_energy[e] = 0;
                  elements.plastic_energy[e]   = 0;
                  ++totals.newly_failed;
                  continue;
                }

              // End-of-step geometry and frame.
              double Q[3][3], a[8][3];
              local_frame(s.end_modes, Q);
              to_local(Q, s.end_modes, a);
              double F[8][3] = {};
              bool   inverted = false;
              for (unsigned int k = 0; k < shell.thickness_points; ++k)
                {
                  double       Ji[3][3];
                  const double det = jacobian_inverse(a, zeta[k], Ji);
                  inverted |= !(det > 0);
                  const double dV = 4 * weight[k] * det;
                  double       S[3][3];
                  for (unsigned int i = 0; i < 3; ++i)
                    for (unsigned int j = 0; j < 3; ++j)
                      S[i][j] = dV * (points[k].stress[i][j] - (i == j ? q_new : 0.));
                  // F_p = Σ_k dV σ J⁻ᵀ ∂φ_p/∂ξ: rows of J⁻¹ (ζ-weighted for ξζ, ηζ).
                  for (unsigned int i = 0; i < 3; ++i)
                    for (unsigned int c = 0; c < 3; ++c)
                      {
                        const double r = S[i][0] * Ji[c][0] + S[i][1] * Ji[c][1] + S[i][2] * Ji[c][2];
                        F[linear_mode[c]][i] += r;
                        if (c == 0)
                          F[5][i] += zeta[k] * r;
                        else if (c == 1)
                          F[6][i] += zeta[k] * r;
                      }
                }
              if (inverted)
                {
                  if (totals.inverted_element < 0)
                    totals.inverted_element = e;
                  continue;
                }
              // Hourglass resultants on the orthogonal modes q3, q5, q6, q7
              // (conjugates of the measures) and, through q_p = ũ_p - L0 a_p,
              // on the linear modes.
              {
                double       J0i[3][3];
                jacobian_inverse(a, 0., J0i);
                const double A = norm(a[1]), B = norm(a[2]), H = norm(a[4]);
                const double Gq[4][3] = {{Qh[0], Qh[1], Qh[4] / A + Qh[5] / B},
                                         {0, Qh[5] / H, 0},
                                         {Qh[4] / H, 0, 0},
                                         {Qh[2], Qh[3], Qh[6]}};
                constexpr unsigned int modes[4] = {3, 5, 6, 7};
                for (unsigned int m = 0; m < 4; ++m)
                  {
                    const unsigned int p = modes[m];
                    double             sc[3];
                    for (unsigned int c = 0; c < 3; ++c)
                      sc[c] = J0i[c][0] * a[p][0] + J0i[c][1] * a[p][1] + J0i[c][2] * a[p][2];
                    for (unsigned int i = 0; i < 3; ++i)
                      {
                        F[p][i] += Gq[m][i];
                        for (unsigned int c = 0; c < 3; ++c)
                          F[linear_mode[c]][i] -= sc[c] * Gq[m][i];
                      }
                  }
              }
              // Back to global components, then to the nodes.
              double Fg[8][3], f[8][3];
              for (unsigned int p = 0; p < 8; ++p)
                for (unsigned int c = 0; c < 3; ++c)
                  Fg[p][c] = Q[0][c] * F[p][0] + Q[1][c] * F[p][1] + Q[2][c] * F[p][2];
              Hexahedron::from_modes(Fg, f);
              for (unsigned int I = 0; I < 8; ++I)
                for (unsigned int c = 0; c < 3; ++c)
                  nodal.force[elements.nodes[e][I] + c] -= f[I][c];

              // The element's state: thickness means in global components.
              SymmetricTensor<2, 3> global_stress, global_plastic_strain;
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int j = i; j < 3; ++j)
                  for (unsigned int k = 0; k < 3; ++k)
                    for (unsigned int l = 0; l < 3; ++l)
                      {
                        global_stress[i][j] += Q[k][i] * mean_stress[k][l] * Q[l][j];
                        global_plastic_strain[i][j] += Q[k][i] * mean_plastic_strain[k][l] * Q[l][j];
                      }
              state.stress                    = global_stress;
              state.plastic_strain            = global_plastic_strain;
              state.equivalent_plastic_strain = mean_eq;
            }
        }
      return totals;
    }


    double
    solid_shell_stable_time_step(const Material::Interface &model,
                                 const NodalView &          nodal,
                                 const ElementArrays &      elements,
                                 const unsigned int         begin,
                                 const unsigned int         end,
                                 const bool                 current_configuration,
                                 const bool                 mass_scaled,
                                 const double               minimum_in_plane)
    {
      double dt = std::numeric_limits<double>::infinity();
      if (model.p_wave_modulus() <= 0)
        return dt;
      // With the thickness modes mass-scaled, the thickness strain cannot
      // follow the fastest in-plane modes, and an element's highest mode
      // is its dilatation at the modulus λ + 2G + 2λ = 3K rather than
      // λ + 2G (measured by power iteration on M_s⁻¹K: a free element
      // reaches ω = 2 sqrt(3K/ρ)/l, a free 4 x 4 plate 1.12 · 2c/l;
      // doc/formulation.md, "Selective mass scaling").
      double modulus = model.p_wave_modulus();
      if (mass_scaled)
        if (const auto *elastic = dynamic_cast<const Material::ElasticMaterial *>(&model))
          modulus += 2 * elastic->elastic_constants().lame_lambda;
      for (unsigned int e = begin; e < end; ++e)
        {
          if (elements.states[e].failed)
            continue;
          double x[8][3];
          gather_positions(nodal, elements.nodes[e], current_configuration, x);
          const SolidShell::Lengths l = SolidShell::lengths(x, mass_scaled ? minimum_in_plane : 0.);
          const double              V = l.volume;
          const double length = mass_scaled ? l.in_plane : *std::min_element(l.across.begin(), l.across.end());
          const double rho = elements.density[e] * elements.reference_volume[e] / std::max(V, 1e-300);
          const double c   = std::sqrt(modulus / rho);
          dt               = std::min(dt, (V > 0 ? length : 0.) / c);
        }
      return dt;
    }
  } // namespace Solver
} // namespace IceImpact
