// The closed-form axis identification as JSON (SI units: metres, radians),
// for `identify-axes --json` (schema in docs/estimation.md).
#pragma once

#include <string>

#include "estimation/axis_experiment.hpp"
#include "model/model.hpp"

namespace kinsynth {

// {data, axes: [{joint, type, point, direction, rms_residual, radius?}],
// angles: [{first, second, angle}], chain, model}: `model` gives the
// joints' names and types, `model` in the document is the text of the
// first-approximation model.
std::string axes_json(const std::string& data_file, const Model& model, const AxisExperiment& e);

}  // namespace kinsynth
