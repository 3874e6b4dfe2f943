// The HTML report of `kinsynth validate --report DIR`: the error statistics
// of each model and the error of every pose, before (nominal) and after
// (calibrated) calibration when both models are given.
#pragma once

#include <string>
#include <vector>

#include "cli/validation_report.hpp"

namespace kinsynth::cli {

void write_validation_report(const std::string& dir, const std::string& title,
                             const std::vector<NamedValidation>& models);

}  // namespace kinsynth::cli
