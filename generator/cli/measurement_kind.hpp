// --measure for commands that read a measurement file.
#pragma once

#include <string>
#include <string_view>

#include "analysis/measurement.hpp"
#include "cli/command_builder.hpp"
#include "kinematics/jacobian.hpp"

namespace kinsynth::cli {

// Binds --data FILE and --measure KIND, the options read by
// measurement_kind().
void bind_measurement_file_options(CommandBuilder& command, std::string& data, std::string& measure);

// The rig named by --measure, checked against what the file `data` holds
// (position or pose columns); empty `measure` means what the file holds,
// measured in the base frame. Throws CommandError.
MeasurementKind measurement_kind(const std::string& measure, Measurement in_file, const std::string& data);

}  // namespace kinsynth::cli
