// The HTML report of `kinsynth identify --report DIR`: the fit's summary and
// warnings, the estimates with error bars, and the residual of every pose
// before and after calibration.
#pragma once

#include <ostream>
#include <string>

#include <Eigen/Core>

#include "estimation/calibration.hpp"

namespace kinsynth::cli {

// `summary` is a paragraph the text output also prints (the robust loss and
// how its scale was found; empty for plain least squares); `observations`
// the data fitted.
void write_identify_report(const std::string& dir, const std::string& title, const CalibrationResult& result,
                           const Observations& observations, const std::string& summary, std::ostream& note);

}  // namespace kinsynth::cli
