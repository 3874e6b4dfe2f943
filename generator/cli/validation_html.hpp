// The HTML report of `kinsynth validate --report DIR`: the error statistics
// of each model and the error of every pose, before (nominal) and after
// (calibrated) calibration when both models are given. The same sections
// report `identify --holdout` and `--validate` in the identify report.
#pragma once

#include <string>
#include <vector>

#include "cli/validation_report.hpp"
#include "report/html_report.hpp"

namespace kinsynth::cli {

// The table of every model's errors and the per-pose figures, named
// `figure_prefix`position_error and ..orientation_error; poses by their
// number in the file.
void add_validation_sections(HtmlReport& r, const std::vector<NamedValidation>& models, const std::string& figure_prefix);

void write_validation_report(const std::string& dir, const std::string& title,
                             const std::vector<NamedValidation>& models);

}  // namespace kinsynth::cli
