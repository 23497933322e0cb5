#pragma once

#include <ice_impact/material/material_model.h>
#include <ice_impact/material_point/load_path.h>

#include <string>
#include <vector>

namespace IceImpact
{
  namespace MaterialPoint
  {
    /** The state of the point after one step of a path. */
    struct Record
    {
      unsigned int                          step = 0;
      dealii::SymmetricTensor<2, 3>         strain; ///< accumulated small strain
      Material::PointState                  state;
      /** The model's history row (Material::Interface::history_names()). */
      std::vector<double>                   history;
      double                                yield_function = 0.;
      Material::FailureMode                 failure        = Material::FailureMode::none;
    };

    /**
     * Drives one material point of @p model along a mixed stress/strain
     * path. Strain-controlled components get their increments directly;
     * the strain increments of stress-controlled components are found by
     * Newton's method on the stress residual with a finite-difference
     * tangent of the model's own stress update (so any model works).
     * The point's failure criterion is checked after each step (the point
     * stands for an element); a failed point ends the path, its last record
     * showing the state at failure.
     */
    class Driver
    {
    public:
      explicit Driver(const Material::Interface &model);

      /**
       * Run @p segments from @p initial (whose temperature must be set;
       * the history row is created and initialize_point() called here). Returns one record per step,
       * the initial state first. Throws std::runtime_error naming the step
       * if the stress targets cannot be met (e.g. a prescribed stress above
       * the strength of a perfectly plastic material).
       */
      std::vector<Record>
      run(const std::vector<PathSegment> &segments, Material::PointState initial) const;

    private:
      const Material::Interface &model;
    };

    /** The record's values as one CSV row (see csv_header()), its history last. */
    std::string
    csv_row(const Record &record);

    /**
     * Header of the material-point CSV files: strain, stress and the common
     * state, then the history of @p model under its history_names().
     */
    std::string
    csv_header(const Material::Interface &model);
  } // namespace MaterialPoint
} // namespace IceImpact
