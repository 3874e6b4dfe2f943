// `kinsynth identify --json`: the calibration as one JSON object, in SI
// units (metres, radians); the schema is documented in docs/estimation.md.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "estimation/calibration.hpp"
#include "estimation/pose_residuals.hpp"
#include "estimation/validation.hpp"

namespace kinsynth {

// A validation on data the fit did not see: its name ("held out", the
// file) and the nominal and the calibrated model's errors.
struct ValidationRecord {
  std::string data;
  ModelValidation nominal, calibrated;
};

std::string calibration_json(const CalibrationResult& r, const std::string& data_file, const ResidualReport& residuals,
                             const std::vector<ValidationRecord>& validations);

}  // namespace kinsynth
