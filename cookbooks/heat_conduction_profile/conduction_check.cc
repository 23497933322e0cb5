// Cookbook check: the 'heat conduction' temperature profile, loaded from its
// library by the scenario's 'Additional shared libraries' entry, through
// the whole collision set-up. Independent reference: the heat equation
// dT/dt = κ d²T/dd² solved by explicit finite differences on 0 <= d <= 10 m
// (T = T_s at d = 0 from t = 0 on, T = T_c initially and at d = 10 m),
// 2.5 mm cells, to the exposure time. Checks:
// - every element's temperature equals the finite-difference solution at
//   the element's depth within 0.01 °C (the difference scheme's error is
//   below 1e-3 °C at this spacing);
// - maximum principle: all temperatures lie between T_c and T_s, those of
//   the surface elements near T_s;
// - a non-positive 'Exposure time' is refused naming the entry.
#include <deal.II/base/mpi.h>

#include <ice_impact/application.h>
#include <ice_impact/collision/collision_run.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <iostream>
#include <vector>

using namespace IceImpact;

namespace
{
  /** T(d) at time @p t on the grid d_i = i h, i = 0..n (explicit Euler, r = 0.4). */
  std::vector<double>
  finite_difference_solution(const double Ts, const double Tc, const double kappa, const double t,
                             const double length, const unsigned int n)
  {
    const double        h = length / n;
    const unsigned int  steps = static_cast<unsigned int>(std::ceil(t * kappa / (0.4 * h * h)));
    const double        r = kappa * (t / steps) / (h * h);
    std::vector<double> T(n + 1, Tc), next(n + 1);
    T[0] = next[0] = Ts;
    next[n]        = Tc;
    for (unsigned int s = 0; s < steps; ++s)
      {
        for (unsigned int i = 1; i < n; ++i)
          next[i] = T[i] + r * (T[i - 1] - 2 * T[i] + T[i + 1]);
        T.swap(next);
      }
    return T;
  }

  std::string
  scenario(const std::string &library, const std::string &exposure_time)
  {
    return "set Additional shared libraries = " + library + R"(
    subsection Bodies
      subsection iceberg
        set Shape = sphere
        subsection Shapes
          subsection sphere
            set Radius       = 1
            set Element size = 0.1
          end
        end
        subsection Temperature profile
          set Model               = heat conduction
          set Surface temperature = -1
          set Core temperature    = -16
          subsection heat conduction
            set Exposure time       = )" +
           exposure_time + R"(
            set Thermal diffusivity = 1.2e-6
          end
        end
      end
    end
    subsection Contact
      subsection rigid plate
        set Point = 0, 0, -1
      end
    end
  )";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  bool       ok   = true;
  const auto check = [&](const bool pass, const std::string &what) {
    if (root)
      std::cout << (pass ? "ok   " : "FAIL ") << what << '\n';
    ok = ok && pass;
  };
  if (argc != 2)
    {
      std::cerr << "usage: conduction_check LIBRARY.so\n";
      return 2;
    }

  const double        t = 259200, kappa = 1.2e-6, length = 10;
  const unsigned int  n = 4000;
  const auto          T_fd = finite_difference_solution(-1, -16, kappa, t, length, n);
  const auto          T_at = [&](const double d) {
    const double       x = d / length * n;
    const unsigned int i = std::min(static_cast<unsigned int>(x), n - 1);
    return T_fd[i] + (x - i) * (T_fd[i + 1] - T_fd[i]);
  };

  dealii::ParameterHandler prm;
  read_parameters(prm, scenario(argv[1], "259200"), /*is_file=*/false);
  Collision::Run run;
  run.parse_parameters(prm);
  const auto  solver   = run.make_solver(MPI_COMM_WORLD);
  const auto &elements = solver->get_elements();

  double error = 0, warmest = -1e300, coldest = 1e300;
  for (unsigned int e = 0; e < elements.size(); ++e)
    {
      const auto &state = elements.states[e];
      error   = std::max(error, std::abs(state.temperature - T_at(state.depth)));
      warmest = std::max(warmest, state.temperature);
      coldest = std::min(coldest, state.temperature);
    }
  error   = dealii::Utilities::MPI::max(error, MPI_COMM_WORLD);
  warmest = dealii::Utilities::MPI::max(warmest, MPI_COMM_WORLD);
  coldest = dealii::Utilities::MPI::min(coldest, MPI_COMM_WORLD);
  check(error <= 0.01, "element temperature = heat-equation solution at its depth (3 days), largest "
                         "difference " + std::to_string(error) + " C");
  check(warmest <= -1 && coldest >= -16 && warmest > -2,
        "maximum principle: element temperatures " + std::to_string(coldest) + " to " +
          std::to_string(warmest) + " C lie in [-16, -1] C, the warmest near the surface's -1 C");

  try
    {
      dealii::ParameterHandler bad;
      read_parameters(bad, scenario(argv[1], "0"), false);
      Collision::Run bad_run;
      bad_run.parse_parameters(bad);
      bad_run.make_solver(MPI_COMM_WORLD);
      check(false, "Exposure time = 0 is refused");
    }
  catch (const InputError &error)
    {
      check(error.entry_path().find("heat conduction/Exposure time") != std::string::npos,
            std::string("Exposure time = 0 is refused: ") + error.what());
    }
  return ok ? 0 : 1;
}
