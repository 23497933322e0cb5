// Study tool for doc/ice_model.md, "Temperature-gradient cube: tensile
// erosion" (not a test, not a benchmark): runs a collision scenario and
// reports, for the elements that fail by the tensile cut-off, where they are,
// their temperature, the nominal strain at failure and their stress state
// (pressure p, sqrt(J2), hourglass energy / internal energy) one step
// before failure against the mean of their face neighbours.
//
//   gradient-cube-study prm/gradient_cube_quarter.prm ["set ... = ...; ..."]
//
// The optional second argument is parameter-file text applied on top (entries
// in the form 'subsection A/B: entry = value', separated by ';').

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/material/point_state.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

using namespace IceImpact;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 2)
    {
      std::cerr << "usage: gradient-cube-study file.prm [\"A/B: entry = value; ...\"]\n";
      return 1;
    }
  dealii::ParameterHandler prm;
  declare_parameters(prm);
  prm.parse_input(argv[1], "", true);
  double height = 0.2, element = 0.01;
  if (argc > 2)
    for (const std::string &item : dealii::Utilities::split_string_list(argv[2], ';'))
      {
        const auto colon = item.find(':'), eq = item.find('=');
        const std::string path  = dealii::Utilities::trim(item.substr(0, colon));
        const std::string entry = dealii::Utilities::trim(item.substr(colon + 1, eq - colon - 1));
        const std::string value = dealii::Utilities::trim(item.substr(eq + 1));
        const auto        sections = dealii::Utilities::split_string_list(path, '/');
        for (const auto &s : sections)
          prm.enter_subsection(s);
        prm.set(entry, value);
        for (unsigned int k = 0; k < sections.size(); ++k)
          prm.leave_subsection();
      }
  prm.enter_subsection("Bodies");
  prm.enter_subsection("iceberg");
  prm.enter_subsection("Shapes");
  prm.enter_subsection("block");
  height  = dealii::Utilities::string_to_double(
    dealii::Utilities::split_string_list(prm.get("Size"))[2]);
  element = prm.get_double("Element size");
  prm.leave_subsection();
  prm.leave_subsection();
  prm.leave_subsection();
  prm.leave_subsection();
  prm.enter_subsection("Contact");
  prm.enter_subsection("rigid plate");
  const double speed = std::abs(dealii::Utilities::string_to_double(
    dealii::Utilities::split_string_list(prm.get("Velocity"))[2]));
  prm.leave_subsection();
  prm.leave_subsection();

  Collision::Run run;
  run.parse_parameters(prm);
  auto solver = run.make_solver(MPI_COMM_WORLD);
  const auto &tria_cells = solver->get_dof_handler();
  const unsigned int n_cells = tria_cells.get_triangulation().n_active_cells();

  // Per cell (active_cell_index): the state of the last step.
  std::vector<double> p(n_cells, 0), j2(n_cells, 0), hg(n_cells, 0), internal(n_cells, 0);
  std::vector<char>   failed(n_cells, 0);
  struct Failure
  {
    dealii::Point<3> center;
    double temperature, strain, p, sqrt_j2, p_neighbours, sqrt_j2_neighbours, hourglass_ratio;
    bool   tension;
  };
  std::vector<Failure> failures;
  double first_strain = -1;
  double hg_at_first = 0, internal_at_first = 0;

  while (!solver->finished())
    {
      auto &elements = solver->get_elements();
      const auto &cells = solver->get_element_cells();
      for (unsigned int e = 0; e < elements.size(); ++e)
        {
          const unsigned int c = cells[e]->active_cell_index();
          p[c]        = Material::pressure(elements.states[e].stress);
          j2[c]       = Material::second_deviatoric_invariant(elements.states[e].stress);
          hg[c]       = elements.hourglass_energy[e];
          internal[c] = elements.internal_energy[e];
        }
      const unsigned int tension_before = solver->n_failed_in_tension();
      solver->advance();
      auto &after = solver->get_elements();
      const auto &after_cells = solver->get_element_cells();
      const bool tension_now = solver->n_failed_in_tension() > tension_before;
      for (unsigned int e = 0; e < after.size(); ++e)
        {
          const auto &cell = after_cells[e];
          const unsigned int c = cell->active_cell_index();
          if (!after.states[e].failed || failed[c])
            continue;
          failed[c] = 1;
          Failure f;
          f.center      = cell->center();
          f.temperature = after.states[e].temperature;
          f.strain      = speed * solver->get_time() / height;
          f.p           = p[c];
          f.sqrt_j2     = std::sqrt(j2[c]);
          f.tension     = tension_now && p[c] < 0;
          double pn = 0, jn = 0;
          unsigned int nn = 0;
          for (const unsigned int face : cell->face_indices())
            if (!cell->at_boundary(face))
              {
                const unsigned int k = cell->neighbor(face)->active_cell_index();
                if (failed[k])
                  continue;
                pn += p[k];
                jn += std::sqrt(j2[k]);
                ++nn;
              }
          f.p_neighbours       = nn ? pn / nn : 0;
          f.sqrt_j2_neighbours = nn ? jn / nn : 0;
          f.hourglass_ratio    = internal[c] != 0 ? hg[c] / internal[c] : 0;
          if (first_strain < 0)
            {
              first_strain      = f.strain;
              const auto energy = solver->energies();
              hg_at_first       = energy.hourglass;
              internal_at_first = energy.elastic + energy.plastic;
            }
          failures.push_back(f);
        }
    }
  const auto energy = solver->energies();

  std::cout << std::setprecision(4);
  unsigned int n_tension = 0;
  std::map<std::pair<int, int>, unsigned int> columns;
  std::map<int, unsigned int>                 layers;
  double sp = 0, sj = 0, spn = 0, sjn = 0, shg = 0, st = 0;
  for (const auto &f : failures)
    {
      const int ix = int(std::floor(std::abs(f.center[0]) / element));
      const int iy = int(std::floor(std::abs(f.center[1]) / element));
      const int iz = int(std::floor(f.center[2] / element));
      ++columns[{std::min(ix, iy), std::max(ix, iy)}];
      ++layers[iz];
      n_tension += f.tension;
      sp += f.p, sj += f.sqrt_j2, spn += f.p_neighbours, sjn += f.sqrt_j2_neighbours,
        shg += f.hourglass_ratio, st += f.temperature;
    }
  const double n = std::max<std::size_t>(1, failures.size());
  std::cout << "failed elements: " << failures.size() << " (tension " << n_tension << ")\n"
            << "first failure at nominal strain " << 100 * first_strain << " %\n"
            << "mean over failing elements one step before failure: T = " << st / n
            << " C, p = " << sp / n / 1e6 << " MPa, sqrt(J2) = " << sj / n / 1e6
            << " MPa, hourglass/internal energy = " << shg / n << "\n"
            << "mean of their face neighbours:                      p = " << spn / n / 1e6
            << " MPa, sqrt(J2) = " << sjn / n / 1e6 << " MPa\n"
            << "global hourglass / internal energy at first failure: "
            << (internal_at_first > 0 ? hg_at_first / internal_at_first : 0.)
            << ", at the end: " << energy.hourglass / (energy.elastic + energy.plastic) << "\n"
            << "failures by column (min(ix,iy), max(ix,iy)), index from the symmetry planes or axis:";
  for (const auto &[k, v] : columns)
    std::cout << " (" << k.first << "," << k.second << "):" << v;
  std::cout << "\nfailures by layer iz (0 = far face):";
  for (const auto &[k, v] : layers)
    std::cout << " " << k << ":" << v;
  std::cout << "\nfirst ten:\n";
  for (unsigned int k = 0; k < std::min<std::size_t>(10, failures.size()); ++k)
    {
      const auto &f = failures[k];
      std::cout << "  x = " << f.center << "  T = " << f.temperature << "  strain "
                << 100 * f.strain << " %  p = " << f.p / 1e6 << "  sqrtJ2 = " << f.sqrt_j2 / 1e6
                << "  neighbours p = " << f.p_neighbours / 1e6
                << "  sqrtJ2 = " << f.sqrt_j2_neighbours / 1e6 << "  hg/int = " << f.hourglass_ratio
                << (f.tension ? "  tension" : "") << "\n";
    }
  std::cout << "energy: elastic " << energy.elastic << " plastic " << energy.plastic
            << " hourglass " << energy.hourglass << " eroded internal " << energy.eroded_internal
            << " balance error " << energy.relative_error() << "\n";
  return 0;
}
