// The one layout a cell's state has in a checkpoint and in a migration
// between ranks (solver/cell_record.h): every entry of ElementArrays that
// an element carries (its Record: state, hourglass forces, energies, bulk
// viscosity, pair mass, damage, non-local measures, history row and
// thickness points) comes back unchanged from a CellRecord written and read
// again, with the nodal values of its 8 vertices beside it. The reference
// is the element itself, filled with distinct values in every entry.
//
// The entries an element does not carry are rebuilt from the mesh and the
// material (nodes, cell index, points' place, step factor, crack speed
// rate, softening strain, failure strain scale: element_builder.cc). The last
// check counts ElementArrays' members: a new array fails it until it is
// added to the Record (record(), assign()) or to the rebuilt ones, and to
// this test.

#include <ice_impact/solver/cell_record.h>

#include <random>
#include <vector>

#include "tests.h"

using namespace IceImpact::Solver;
using testing::check;

int
main()
{
  std::mt19937                           rng(3);
  std::uniform_real_distribution<double> value(-1, 1);
  ElementArrays                          elements;
  elements.history_stride = 5;
  elements.resize(2);
  elements.max_points = 3;
  elements.add_points(1, 3); // a solid shell; element 0 is a hexahedron
  for (unsigned int e = 0; e < 2; ++e)
    {
      auto &state = elements.states[e];
      for (unsigned int k = 0; k < 6; ++k)
        {
          state.stress.access_raw_entry(k)         = value(rng);
          state.plastic_strain.access_raw_entry(k) = value(rng);
        }
      state.equivalent_plastic_strain = value(rng);
      state.temperature               = value(rng);
      state.depth                     = value(rng);
      for (double &q : elements.hourglass[e])
        q = value(rng);
      for (double *x : {&elements.reference_volume[e], &elements.density[e], &elements.internal_energy[e],
                        &elements.hourglass_energy[e], &elements.bulk_viscosity[e], &elements.plastic_energy[e],
                        &elements.fade[e], &elements.nonlocal_pressure[e], &elements.nonlocal_strain[e]})
        *x = value(rng);
      for (double &m : elements.pair_mass[e])
        m = value(rng);
      for (unsigned int k = 0; k < elements.history_stride; ++k)
        elements.history_row(e)[k] = value(rng);
    }
  for (auto &point : elements.points)
    point.stress[0][1] = value(rng);
  for (double &h : elements.point_history)
    h = value(rng);

  const unsigned int n_values = 12;
  const CellRecord   layout(elements.history_stride, elements.max_points, n_values);
  ElementArrays      copy;
  copy.history_stride = elements.history_stride;
  copy.max_points     = elements.max_points;
  copy.resize(2);
  bool nodal_ok = true;
  for (unsigned int e = 0; e < 2; ++e)
    {
      std::vector<char>           bytes(layout.size(), 0);
      const ElementArrays::Record record = elements.record(e);
      layout.write(bytes.data(), CellRecord::element, &record);
      for (unsigned int j = 0; j < 8 * n_values; ++j)
        layout.nodal_values(bytes.data())[j] = 100 * e + j;
      // Through a copy of the bytes, as a migration or a file carries them.
      const std::vector<char> carried = bytes;
      check(CellRecord::kind(carried.data()) == CellRecord::element, "element " + std::to_string(e) + ": the flag");
      copy.assign(e, layout.element_record(carried.data()));
      for (unsigned int j = 0; j < 8 * n_values; ++j)
        nodal_ok = nodal_ok && layout.nodal_values(carried.data())[j] == 100 * e + j;
    }
  check(nodal_ok, "the nodal values of the 8 vertices come back beside the record");

  bool same = true;
  for (unsigned int e = 0; e < 2; ++e)
    {
      const auto &a = elements.states[e], &b = copy.states[e];
      same = same && a.stress == b.stress && a.plastic_strain == b.plastic_strain &&
             a.equivalent_plastic_strain == b.equivalent_plastic_strain && a.temperature == b.temperature &&
             a.depth == b.depth && elements.hourglass[e] == copy.hourglass[e] &&
             elements.pair_mass[e] == copy.pair_mass[e];
      for (const auto member :
           {&ElementArrays::reference_volume, &ElementArrays::density, &ElementArrays::internal_energy,
            &ElementArrays::hourglass_energy, &ElementArrays::bulk_viscosity, &ElementArrays::plastic_energy,
            &ElementArrays::fade, &ElementArrays::nonlocal_pressure, &ElementArrays::nonlocal_strain})
        same = same && (elements.*member)[e] == (copy.*member)[e];
      for (unsigned int k = 0; k < elements.history_stride; ++k)
        same = same && elements.history_row(e)[k] == copy.history_row(e)[k];
    }
  check(same, "every carried entry of both elements is unchanged");
  check(copy.n_points[0] == 0 && copy.n_points[1] == 3 && copy.points.size() == 3 &&
          copy.points[1].stress == elements.points[1].stress && copy.point_history == elements.point_history,
        "the solid shell's thickness points and their history rows are unchanged");

  // 23 arrays and two counts (history_stride, max_points, with their
  // padding less than one more array): see above.
  constexpr std::size_t arrays = 23;
  check(sizeof(ElementArrays) / sizeof(std::vector<double>) == arrays,
        "ElementArrays has the 23 arrays this test and the Record know of");
  return testing::finish();
}
