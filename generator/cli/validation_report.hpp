// The text of a validation: overall error statistics for one or two models
// (nominal and calibrated) and the per-pose errors.
#pragma once

#include <string>
#include <vector>

#include "estimation/validation.hpp"

namespace kinsynth::cli {

struct NamedValidation {
  std::string name;  // "nominal", "calibrated"
  ModelValidation validation;
};

// Mean, RMS and max of the position error (mm) and, for pose data, of the
// orientation error (deg), one line per model; then with `per_pose` one
// line per pose with each model's errors.
std::string validation_report(const std::vector<NamedValidation>& models, bool per_pose);

}  // namespace kinsynth::cli
