#include <deal.II/base/mpi.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include <ice_impact/solver/vtu_output.h>

#include <algorithm>
#include <cmath>

namespace IceImpact
{
  namespace Solver
  {
    using namespace dealii;

    namespace
    {
      /**
       * Append the fields of @p model_fields that @p names lacks; return the
       * column of each of them in @p names.
       */
      std::vector<unsigned int>
      add_fields(std::vector<std::string> &names, const std::vector<std::string> &model_fields)
      {
        std::vector<unsigned int> columns;
        for (const std::string &name : model_fields)
          {
            const auto found = std::find(names.begin(), names.end(), name);
            columns.push_back(found - names.begin());
            if (found == names.end())
              names.push_back(name);
          }
        return columns;
      }


      /** Let @p data_out write the own active cells that @p shown marks (by active cell index). */
      void
      show_only(DataOut<3> &data_out, const std::vector<bool> &shown)
      {
        const auto next_shown = [&shown](const Triangulation<3> &tria, auto cell) {
          for (++cell; cell != tria.end(); ++cell)
            if (cell->is_active() && cell->is_locally_owned() && shown[cell->active_cell_index()])
              return cell;
          return typename Triangulation<3>::cell_iterator(tria.end());
        };
        data_out.set_cell_selection(
          [next_shown, &shown](const Triangulation<3> &tria) {
            const auto cell = tria.begin();
            if (cell != tria.end() && cell->is_active() && cell->is_locally_owned() &&
                shown[cell->active_cell_index()])
              return cell;
            return next_shown(tria, cell);
          },
          next_shown);
      }


      /**
       * The cell fields by active cell index: @p names (every model's
       * first, @p n_common of them, then the models' history fields) and
       * which cells @p selection shows.
       */
      std::vector<Vector<float>>
      cell_fields(const ExplicitSolver &solver, const VtuSelection &selection, std::vector<std::string> &names,
                  unsigned int &n_common, std::vector<bool> &shown)
      {
        const auto &bodies        = solver.get_bodies();
        const auto &parts         = solver.get_parts();
        const auto &elements      = solver.get_elements();
        const auto &element_cells = solver.get_element_cells();
        // Cell data, indexed by active cell index; eroded cells are not written.
        // The fields every model has, then the history fields that the
        // models name (Material::Interface::history_names()): the union over
        // the bodies' materials; a cell whose model lacks a field shows 0.
        const unsigned int n_cells = solver.get_dof_handler().get_triangulation().n_active_cells();
        names = {"sigma_xx", "sigma_yy", "sigma_zz",    "sigma_yz", "sigma_xz", "sigma_xy",
                 "von_mises", "pressure", "J2",         "eps_eq",   "temperature", "depth",
                 "part",     "mpi_rank", "damage",     "nonlocal_pressure", "internal_energy", "hourglass_energy"};
        // The fields above are every model's; the models' history fields follow.
        n_common = names.size();
        std::vector<std::vector<unsigned int>> history_columns;
        for (const auto &body : bodies)
          history_columns.push_back(add_fields(names, body.material->history_names()));
        const unsigned int n_fields = names.size();
        std::vector<Vector<float>> cell_data(n_fields, Vector<float>(n_cells));
        shown.assign(n_cells, false);
        const unsigned int         rank = Utilities::MPI::this_mpi_process(solver.get_communicator());
        for (unsigned int e = 0; e < elements.size(); ++e)
          {
            const Material::PointState &s = elements.states[e];
            if (s.failed || !selection.shows_body(parts[element_cells[e]->material_id()].body))
              continue;
            const unsigned int c = element_cells[e]->active_cell_index();
            shown[c]             = true;
            const unsigned int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
            for (unsigned int k = 0; k < 6; ++k)
              cell_data[k][c] = s.stress[ij[k][0]][ij[k][1]];
            const double J2  = Material::second_deviatoric_invariant(s.stress);
            cell_data[6][c]  = std::sqrt(3. * J2);
            cell_data[7][c]  = Material::pressure(s.stress);
            cell_data[8][c]  = J2;
            cell_data[9][c]  = s.equivalent_plastic_strain;
            cell_data[10][c] = s.temperature;
            cell_data[11][c] = s.depth;
            cell_data[12][c] = element_cells[e]->material_id();
            cell_data[13][c] = rank;
            // Tensile damage of 'erode (crack speed)' (0: intact).
            cell_data[14][c] = elements.fade[e];
            // The pressure the non-local criterion reads (0 where the body's
            // criterion is local), and the stress and hourglass work per unit
            // volume: where the hourglass modes take energy the one-point
            // element's stresses are not the whole story.
            cell_data[15][c] = elements.nonlocal_pressure[e];
            cell_data[16][c] = elements.internal_energy[e] / elements.reference_volume[e];
            cell_data[17][c] = elements.hourglass_energy[e] / elements.reference_volume[e];
            const double *history = elements.history_row(e);
            const auto &  columns = history_columns[parts[element_cells[e]->material_id()].body];
            for (unsigned int k = 0; k < columns.size(); ++k)
              cell_data[columns[k]][c] = history[k];
          }
        return cell_data;
      }
    } // namespace


    std::string
    write_vtu(const ExplicitSolver &solver, const std::string &directory, const std::string &basename,
              const unsigned int counter, const VtuSelection &selection)
    {
      std::vector<std::string>         names;
      unsigned int                     n_common = 0;
      std::vector<bool>                shown;
      const std::vector<Vector<float>> cell_data = cell_fields(solver, selection, names, n_common, shown);
      const unsigned int               n_fields  = names.size();

      DataOut<3> data_out;
      data_out.attach_dof_handler(solver.get_dof_handler());
      show_only(data_out, shown);

      const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector_field(
        3, DataComponentInterpretation::component_is_part_of_vector);
      // DataOut reads ghost entries: give it ghosted copies.
      VectorType u(solver.get_displacement()), v(solver.get_velocity());
      u.update_ghost_values();
      v.update_ghost_values();
      // With every element eroded there are no DoFs (and no cells to show);
      // deal.II cannot ghost an empty vector, so the snapshot is cells only.
      if (solver.get_dof_handler().n_dofs() > 0)
        {
          if (selection.shows("displacement"))
            data_out.add_data_vector(u, std::vector<std::string>(3, "displacement"),
                                     DataOut<3>::type_dof_data, vector_field);
          if (selection.shows("velocity"))
            data_out.add_data_vector(v, std::vector<std::string>(3, "velocity"),
                                     DataOut<3>::type_dof_data, vector_field);
        }
      // The six stresses are the group 'stress', the models' fields the
      // group 'history'.
      for (unsigned int k = 0; k < n_fields; ++k)
        if (selection.shows(names[k], k < 6 ? "stress" : k >= n_common ? "history" : ""))
          data_out.add_data_vector(cell_data[k], names[k], DataOut<3>::type_cell_data);
      data_out.build_patches();
      return data_out.write_vtu_with_pvtu_record(directory + "/", basename, counter, solver.get_communicator(), 5);
    }
  } // namespace Solver
} // namespace IceImpact
