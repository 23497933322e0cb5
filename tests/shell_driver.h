#pragma once

// A serial explicit loop around the solid-shell kernel for the plate
// verification tests (doc/formulation.md, "Solid-shell element"): the
// production kernel (compute_solid_shell_forces), its element orientation,
// its stable step and the selective mass scaling of the solver, but with
// the nodal loads, kinematic constraints and mass-proportional damping
// (dynamic relaxation) that quasi-static reference problems need and a
// collision run does not. Nodes are the mesh vertices: DoF 3 v + c.

#include <deal.II/grid/tria.h>

#include <ice_impact/material/material_model.h>
#include <ice_impact/solver/element_kernel.h>
#include <ice_impact/solver/selective_mass_scaling.h>
#include <ice_impact/solver/solid_shell_kernel.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <vector>

namespace testing
{
  using namespace IceImpact;
  using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

  class ShellDriver
  {
  public:
    /**
     * Every cell of @p mesh a solid-shell element of @p material.
     * @p shell decides thickness points and mass scaling.
     */
    ShellDriver(const dealii::Triangulation<3> &           mesh,
                std::shared_ptr<const Material::Interface> material,
                const Solver::ElementSettings &            settings,
                const Solver::SolidShellSettings &         shell = {})
      : material(std::move(material))
      , settings(settings)
      , shell(shell)
      , n_nodes(mesh.n_vertices())
    {
      for (VectorType *v : {&X, &u, &v, &f, &m, &reaction})
        v->reinit(3 * n_nodes);
      for (unsigned int k = 0; k < n_nodes; ++k)
        for (unsigned int c = 0; c < 3; ++c)
          X[3 * k + c] = mesh.get_vertices()[k][c];

      Solver::ElementArrays &el = elements;
      el.history_stride         = this->material->history_names().size();
      el.max_points             = shell.thickness_points;
      el.resize(mesh.n_active_cells());
      std::vector<Solver::SelectiveMassScaling::Pair> pairs;
      unsigned int                                    e = 0;
      for (const auto &cell : mesh.active_cell_iterators())
        {
          double Xc[8][3], Xl[8][3];
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              Xc[I][c] = cell->vertex(I)[c];
          const auto order = Solver::SolidShell::thickness_order(Xc);
          for (unsigned int I = 0; I < 8; ++I)
            {
              el.nodes[e][I] = 3 * cell->vertex_index(order[I]);
              for (unsigned int c = 0; c < 3; ++c)
                Xl[I][c] = Xc[order[I]][c];
            }
          const Solver::SolidShell::Lengths l = Solver::SolidShell::lengths(Xl);
          el.reference_volume[e]              = l.volume;
          el.density[e]                       = this->material->density();
          el.add_points(e, shell.thickness_points);
          el.pair_mass[e] = {{0, 0, 0}};
          if (shell.mass_scaling)
            el.pair_mass[e] = Solver::SolidShell::pair_mass(Xl, el.density[e], shell.mass_scaling_ratio);
          for (unsigned int d = 0; d < 3; ++d)
            for (unsigned int I = 0; I < 8; ++I)
              if (el.pair_mass[e][d] > 0 && !(I & (1u << d)))
                pairs.push_back({el.nodes[e][I], el.nodes[e][I | (1u << d)], el.pair_mass[e][d]});
          for (unsigned int I = 0; I < 8; ++I)
            for (unsigned int c = 0; c < 3; ++c)
              m[el.nodes[e][I] + c] += el.density[e] * l.volume / 8;
          for (unsigned int k = 0; k < el.n_points[e]; ++k)
            this->material->initialize_point(el.points[el.first_point[e] + k],
                                             el.point_history_row(el.first_point[e] + k));
          ++e;
        }
      cell_pairs = pairs;
    }

    /** Prescribe DoF 3 node + c to velocity @p value (call before run()). */
    void
    prescribe(const unsigned int node, const unsigned int c, const double value = 0)
    {
      prescribed[3 * node + c] = value;
    }

    /** Nodes whose reference position satisfies @p select. */
    std::vector<unsigned int>
    nodes(const std::function<bool(const dealii::Point<3> &)> &select) const
    {
      std::vector<unsigned int> result;
      for (unsigned int k = 0; k < n_nodes; ++k)
        if (select(position(k)))
          result.push_back(k);
      return result;
    }

    dealii::Point<3>
    position(const unsigned int k) const
    {
      return dealii::Point<3>(X[3 * k], X[3 * k + 1], X[3 * k + 2]);
    }

    /** Stable step with the solver's safety factor 0.9 and bulk viscosity term. */
    double
    stable_time_step() const
    {
      const Solver::NodalView view{X.begin(), u.begin(), v.begin(), nullptr};
      double dt = Solver::solid_shell_stable_time_step(*material, view, elements, 0, elements.size(),
                                                       true, shell.mass_scaling);
      const double q = settings.bulk_viscosity ? settings.bulk_viscosity_linear : 0.;
      return 0.9 * dt / (q + std::sqrt(1 + q * q));
    }

    /**
     * Run to @p end_time with nodal loads @p load(t, f) (added to f),
     * damping f -= @p damping m v, and the prescribed velocities. Calls
     * @p monitor after every step (if given).
     */
    void
    run(const double end_time, const std::function<void(double, VectorType &)> &load,
        const double damping, const std::function<void()> &monitor = {})
    {
      if (!scaling_ready)
        {
          std::vector<std::pair<unsigned int, double>> list(prescribed.begin(), prescribed.end());
          scaling.reinit(cell_pairs, {}, list, m); // one rank: no ghost cells
          scaling_ready = true;
          for (const auto &[i, value] : prescribed)
            v[i] = value;
        }
      dt = stable_time_step();
      while (time < end_time * (1 - 1e-12))
        {
          for (unsigned int i = 0; i < u.size(); ++i)
            u[i] += dt * v[i];
          time += dt;
          f = 0;
          const Solver::NodalView view{X.begin(), u.begin(), v.begin(), f.begin()};
          const Solver::KernelTotals totals = Solver::compute_solid_shell_forces(
            *material, settings, shell, dt, view, elements, 0, elements.size());
          hourglass_work += totals.hourglass_work;
          AssertThrow(totals.inverted_element < 0, dealii::ExcMessage("inverted element"));
          load(time, f);
          for (unsigned int i = 0; i < f.size(); ++i)
            f[i] -= damping * m[i] * v[i];
          if (!scaling.empty())
            scaling.effective_force(f, v, dt);
          for (unsigned int i = 0; i < v.size(); ++i)
            v[i] += dt * f[i] / m[i];
          for (const auto &[i, value] : prescribed)
            {
              reaction[i] = m[i] * (value - v[i]) / dt;
              v[i]        = value;
            }
          ++steps;
          if (monitor)
            monitor();
        }
    }

    /** Σ reaction of the prescribed DoFs @p c of @p nodes. */
    double
    reaction_sum(const std::vector<unsigned int> &nodes, const unsigned int c) const
    {
      double r = 0;
      for (const unsigned int k : nodes)
        r += reaction[3 * k + c];
      return r;
    }

    /** Mean displacement component @p c of @p nodes. */
    double
    mean_displacement(const std::vector<unsigned int> &nodes, const unsigned int c) const
    {
      double s = 0;
      for (const unsigned int k : nodes)
        s += u[3 * k + c];
      return s / nodes.size();
    }

    double
    max_speed() const
    {
      double s = 0;
      for (unsigned int i = 0; i < v.size(); ++i)
        s = std::max(s, std::abs(v[i]));
      return s;
    }

    double
    total_mass() const
    {
      double s = 0;
      for (unsigned int i = 0; i < m.size(); i += 3)
        s += m[i];
      return s;
    }

    double
    added_mass() const
    {
      double s = 0;
      for (const auto &b : elements.pair_mass)
        s += 8 * (b[0] + b[1] + b[2]);
      return s;
    }

    std::shared_ptr<const Material::Interface> material;
    Solver::ElementSettings                    settings;
    Solver::SolidShellSettings                 shell;
    unsigned int                               n_nodes;
    VectorType                                 X, u, v, f, m, reaction;
    Solver::ElementArrays                      elements;
    double                                     time = 0, dt = 0, hourglass_work = 0;
    unsigned int                               steps = 0;

  private:
    std::vector<Solver::SelectiveMassScaling::Pair> cell_pairs;
    std::map<unsigned int, double>                  prescribed;
    Solver::SelectiveMassScaling                    scaling;
    bool                                            scaling_ready = false;
  };
} // namespace testing

namespace testing
{
  /**
   * Hull steel (doc/steel_model.md): E = 210 GPa, ν = 0.3, ρ = 7890; "j2
   * steel" with its defaults (σ_y = 285 MPa, E_t = 1 GPa) if @p plastic,
   * else "linear elastic" with the same elasticity.
   */
  inline std::shared_ptr<const IceImpact::Material::Interface>
  hull_steel(const bool plastic, const std::string &extra = "")
  {
    dealii::ParameterHandler prm;
    IceImpact::Material::declare_parameters(prm);
    const std::string name = plastic ? "j2 steel" : "linear elastic";
    prm.parse_input_from_string("subsection Material models\n subsection " + name +
                                "\n  set Young's modulus = 2.1e11\n  set Poisson's ratio = 0.3\n"
                                "  set Density = 7890\n" +
                                extra + " end\nend\n");
    return IceImpact::Material::create(name, prm);
  }
} // namespace testing
