// The HTML report of `kinsynth identify --report DIR`: the fit's summary and
// warnings, the estimates with error bars, and the residual of every pose
// before and after calibration.
#pragma once

#include <ostream>
#include <string>

#include <Eigen/Core>

#include "estimation/calibration.hpp"

namespace kinsynth::cli {

// `summary` is the fit's description as the text output gives it (the
// loss, the measuring frame's start); `observations` the data fitted.
void write_identify_report(const std::string& dir, const std::string& title, const CalibrationResult& result,
                           const Observations& observations, const std::string& summary, std::ostream& note);

}  // namespace kinsynth::cli
