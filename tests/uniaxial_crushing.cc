// Uniaxial crushing of an ice block at uniform temperature: a 0.4 m cube
// of 512 hexahedra on frictionless supports (symmetry planes x = 0, y = 0,
// z = 0) is shortened by a frictionless platen at 0.2 m/s to 1 % strain.
// Once yielding, the axial stress must plateau at the analytic uniaxial
// compressive strength of Table 1 ice (doc/ice_model.md: 9.319 MPa at -1 C,
// 17.113 MPa at -16 C) within 3 %, both as the element stress and as the
// platen reaction divided by the current loaded area.

#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>

#include <cmath>

#include "tests.h"

using namespace IceImpact;
using testing::check;
using testing::fmt;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const auto &[T, strength] : {std::pair{-1., 9.319}, std::pair{-16., 17.113}})
    {
      dealii::ParameterHandler prm;
      declare_parameters(prm);
      prm.parse_input_from_string(R"(
        set Mode = collision
        subsection Bodies
          subsection iceberg
            set Shape = block
            subsection Shapes
              subsection block
                set Size = 0.4, 0.4, 0.4
                set Element size = 0.05
              end
            end

            subsection Boundary conditions
              set Symmetry planes = x 0; y 0; z 0
              set Driven nodes = plane z 0.4
              set Driven components = z
              set Driven velocity = 0, 0, -0.2
            end
          end
        end

        subsection Contact
          set Interfaces = none
        end
        subsection Time
          set End time = 0.02
        end
      )");
      prm.enter_subsection("Bodies");
      prm.enter_subsection("iceberg");
      prm.enter_subsection("Temperature profile");
      prm.set("Model", "constant");
      prm.set("Surface temperature", T);
      prm.leave_subsection();
      prm.leave_subsection();
      prm.leave_subsection();
      Collision::Run run;
      run.parse_parameters(prm);
      auto solver = run.make_solver(MPI_COMM_WORLD);

      // Corner node (0.4, 0.4, 0.4): its lateral displacement gives the area.
      const auto &X      = solver->get_reference_position();
      int         corner = -1;
      for (unsigned int i = 0; i < X.locally_owned_size(); i += 3)
        if (std::abs(X.local_element(i) - 0.4) + std::abs(X.local_element(i + 1) - 0.4) +
              std::abs(X.local_element(i + 2) - 0.4) < 1e-9)
          corner = i;

      double stress_sum = 0, platen_sum = 0;
      unsigned int samples = 0;
      while (!solver->finished())
        {
          solver->advance();
          if (solver->get_time() < 0.6 * 0.02)
            continue;
          double sigma = 0, ux = 0, uy = 0;
          auto & elements = solver->get_elements();
          for (unsigned int e = 0; e < elements.size(); ++e)
            sigma += elements.states[e].stress[2][2];
          if (corner >= 0)
            {
              ux = solver->get_displacement().local_element(corner);
              uy = solver->get_displacement().local_element(corner + 1);
            }
          sigma = dealii::Utilities::MPI::sum(sigma, MPI_COMM_WORLD) / solver->n_active_elements();
          ux    = dealii::Utilities::MPI::sum(ux, MPI_COMM_WORLD);
          uy    = dealii::Utilities::MPI::sum(uy, MPI_COMM_WORLD);
          stress_sum += -sigma;
          platen_sum += -solver->driven_reaction()[2] / ((0.4 + ux) * (0.4 + uy));
          ++samples;
        }
      const double element_stress = stress_sum / samples / 1e6;
      const double platen_stress  = platen_sum / samples / 1e6;
      check(testing::relatively_close(element_stress, strength, 0.03),
            "T = " + fmt(T) + " C: element axial stress " + fmt(element_stress, 4) +
              " MPa (uniaxial strength " + fmt(strength, 5) + " MPa, within 3%)");
      check(testing::relatively_close(platen_stress, strength, 0.03),
            "T = " + fmt(T) + " C: platen force / area " + fmt(platen_stress, 4) + " MPa");
    }
  return testing::finish();
}
