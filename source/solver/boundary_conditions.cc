#include <deal.II/base/function_parser.h>
#include <deal.II/lac/vector.h>

#include <ice_impact/solver/boundary_conditions.h>
#include <ice_impact/utilities/input_error.h>

#include <cmath>
#include <sstream>

namespace IceImpact
{
  namespace Solver
  {
    namespace
    {
      /** The reason in a deal.II exception's text: its "Additional information" paragraph. */
      std::string
      reason(const std::exception &error)
      {
        std::string       text = error.what();
        const std::string mark = "Additional information:";
        const auto        at   = text.find(mark);
        if (at != std::string::npos)
          text = text.substr(at + mark.size());
        std::istringstream lines(text);
        std::string        line, joined;
        while (std::getline(lines, line))
          {
            const auto first = line.find_first_not_of(" \t");
            if (first == std::string::npos || line[first] == '-')
              {
                if (!joined.empty())
                  break;
                continue;
              }
            joined += (joined.empty() ? "" : " ") + line.substr(first);
          }
        return joined.empty() ? "no reason given" : joined;
      }
    } // namespace


    void
    BoundaryConditions::declare_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Boundary conditions");
      const std::string selector_help =
        " A list of criteria separated by ';': 'boundary ID', 'box x0 y0 z0 x1 y1 "
        "z1', 'plane x|y|z VALUE' (reference coordinates) or 'all'; empty: none.";
      prm.declare_entry("Fixed nodes", "", dealii::Patterns::Anything(),
                        "Nodes held fixed (zero velocity)." + selector_help);
      prm.declare_entry("Driven nodes", "", dealii::Patterns::Anything(),
                        "Nodes moved at the constant 'Driven velocity' (the rigid "
                        "driving layer of paper §3.2)." + selector_help);
      prm.declare_entry("Driven velocity", "0, 0, 0",
                        dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                        "Velocity of the driven nodes [m/s] (paper §3.2: 2 m/s).");
      prm.declare_entry("Driven components", "x, y, z",
                        dealii::Patterns::MultipleSelection("x|y|z"),
                        "Velocity components that the driven layer prescribes; the others "
                        "are free (e.g. 'z' for a frictionless platen in a crushing test).");
      prm.declare_entry("Symmetry planes", "", dealii::Patterns::Anything(),
                        "Planes 'x|y|z VALUE' separated by ';' on which nodes keep zero "
                        "normal velocity (symmetry of the model about the plane).");
      prm.declare_entry("Initial velocity", "0, 0, 0",
                        dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                        "Velocity at t = 0 [m/s] of the nodes that 'Initial velocity "
                        "region' selects; the others start at rest.");
      prm.declare_entry("Initial velocity function", "", dealii::Patterns::Anything(),
                        "The initial velocity [m/s] as three expressions 'v_x; v_y; v_z' in "
                        "the reference coordinates x, y, z [m] (deal.II FunctionParser "
                        "syntax), e.g. '-20*y; 20*x; 0' for a spin of 20 rad/s about the z "
                        "axis. It replaces 'Initial velocity' on the nodes of 'Initial "
                        "velocity region'; empty: the constant 'Initial velocity'.");
      prm.declare_entry("Initial velocity region", "all", dealii::Patterns::Anything(),
                        "Nodes that start with 'Initial velocity': 'all', or 'box' and "
                        "'plane' criteria as in 'Fixed nodes' (reference coordinates), e.g. "
                        "one of two bodies set on collision course.");
      prm.declare_entry("Gravity", "0, 0, 0", dealii::Patterns::List(dealii::Patterns::Double(), 3, 3),
                        "Gravitational acceleration g [m/s²] on this body, e.g. '0, 0, "
                        "-9.81': each of its nodes feels the body force m g (lumped mass m); "
                        "its work is external work. Leave 0 where buoyancy carries the "
                        "weight (a floating hull or iceberg).");
      prm.declare_entry("Pressure boundaries", "", dealii::Patterns::List(dealii::Patterns::Integer(0, 255)),
                        "Boundary ids of the faces that carry 'Pressure', e.g. '0'; empty: "
                        "none.");
      prm.declare_entry("Pressure", "0", dealii::Patterns::Anything(),
                        "Pressure p [Pa] on the faces of 'Pressure boundaries' as a "
                        "deal.II FunctionParser expression of the reference coordinates x, "
                        "y, z [m] and the time t [s], e.g. '1e5*min(t/0.01, 1)' for a load "
                        "ramped over 10 ms. Positive pushes into the body; a follower load: "
                        "it acts along each face's current normal on its current area "
                        "(doc/formulation.md, 'Pressure and mass damping'). Its work is "
                        "external work.");
      prm.declare_entry("Mass damping", "0", dealii::Patterns::Double(),
                        "alpha [1/s] of a mass-proportional damping force -alpha m v on every "
                        "node of the body (lumped mass m), for quasi-static checks: about "
                        "2 xi omega damps the mode of angular frequency omega to the fraction "
                        "xi of critical. Its dissipation is the 'damping' energy term. 0: "
                        "none.");
    }


    void
    BoundaryConditions::parse_parameters(dealii::ParameterHandler &prm)
    {
      const ScopedSubsection scope(prm, "Boundary conditions");
      fixed  = NodeSelector(prm.get("Fixed nodes"), "Fixed nodes");
      driven = NodeSelector(prm.get("Driven nodes"), "Driven nodes");
      const auto v = parse_number_list(prm.get("Driven velocity"), "Driven velocity");
      driven_velocity = dealii::Tensor<1, 3>({v[0], v[1], v[2]});
      const std::string components = prm.get("Driven components");
      for (unsigned int c = 0; c < 3; ++c)
        driven_components[c] = components.find(static_cast<char>('x' + c)) != std::string::npos;
      const auto w = parse_number_list(prm.get("Initial velocity"), "Initial velocity");
      initial_velocity = dealii::Tensor<1, 3>({w[0], w[1], w[2]});
      initial_velocity_region = NodeSelector(prm.get("Initial velocity region"), "Initial velocity region");
      initial_velocity_function.reset();
      const std::string expressions = prm.get("Initial velocity function");
      if (expressions.find_first_not_of(" \t") != std::string::npos)
        {
          auto function = std::make_shared<dealii::FunctionParser<3>>(3);
          try
            {
              function->initialize("x,y,z", expressions, {});
              dealii::Vector<double> probe(3);
              function->vector_value(dealii::Point<3>(), probe);
            }
          catch (const std::exception &error)
            {
              input_error("Initial velocity function",
                          "needs three expressions 'v_x; v_y; v_z' in x, y, z; got '" +
                            expressions + "' (" + reason(error) + ")");
            }
          initial_velocity_function = function;
        }
      const auto g = parse_number_list(prm.get("Gravity"), "Gravity");
      gravity      = dealii::Tensor<1, 3>({g[0], g[1], g[2]});
      pressure_boundaries.clear();
      for (const double id : parse_number_list(prm.get("Pressure boundaries"), "Pressure boundaries"))
        pressure_boundaries.insert(static_cast<dealii::types::boundary_id>(id));
      pressure.reset();
      {
        auto   function = std::make_shared<dealii::FunctionParser<3>>(1);
        double probe    = 0;
        try
          {
            function->initialize("x,y,z,t", prm.get("Pressure"), {}, /*time_dependent=*/true);
            probe = function->value(dealii::Point<3>());
          }
        catch (const std::exception &error)
          {
            input_error("Pressure", "needs one expression in x, y, z, t; got '" + prm.get("Pressure") +
                                      "' (" + reason(error) + ")");
          }
        require(std::isfinite(probe), "Pressure", "is not finite at x = y = z = t = 0");
        if (!pressure_boundaries.empty())
          pressure = function;
      }
      mass_damping = get_number(prm, "Mass damping");
      require(mass_damping >= 0, "Mass damping", "must not be negative");

      std::stringstream planes(prm.get("Symmetry planes"));
      std::string       plane;
      while (std::getline(planes, plane, ';'))
        {
          std::istringstream in(plane);
          std::string        axis;
          double             value = 0;
          if (!(in >> axis))
            continue;
          read_number(in, value);
          require(!in.fail() && (axis == "x" || axis == "y" || axis == "z"), "Symmetry planes",
                  "each plane is 'x|y|z VALUE', got '" + plane + "'");
          symmetry_planes.emplace_back(axis[0] - 'x', value);
        }
    }
  } // namespace Solver
} // namespace IceImpact
