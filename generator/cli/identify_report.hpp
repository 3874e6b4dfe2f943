// The HTML report of `kinsynth identify --report DIR`: the fit's summary and
// warnings, the estimates with error bars, the residual of every pose
// before and after calibration (position, and orientation for pose data)
// with the outliers, and the validations (held out or --validate) with
// their likely bad measurements.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimation/calibration.hpp"
#include "estimation/pose_residuals.hpp"
#include "report/calibration_json.hpp"

namespace kinsynth::cli {

// `summary` is a paragraph the text output also prints (the robust loss and
// how its scale was found; empty for plain least squares); `observations`
// the data fitted, `residuals` their report.
void write_identify_report(const std::string& dir, const std::string& title, const CalibrationResult& result,
                           const Observations& observations, const ResidualReport& residuals,
                           const std::vector<ValidationRecord>& validations, const std::string& summary,
                           std::ostream& note);

}  // namespace kinsynth::cli
