// --measure for commands that read a measurement file.
#pragma once

#include <string>

#include "analysis/measurement.hpp"
#include "kinematics/jacobian.hpp"

namespace kinsynth::cli {

// The rig named by --measure, checked against what the file `data` holds
// (position or pose columns); empty `measure` means what the file holds,
// measured in the base frame. Throws CommandError.
MeasurementKind measurement_kind(const std::string& measure, Measurement in_file, const std::string& data);

}  // namespace kinsynth::cli
