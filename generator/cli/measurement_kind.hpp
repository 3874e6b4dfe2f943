// --measure for commands that read a measurement file.
#pragma once

#include <string>
#include <string_view>

#include "analysis/measurement.hpp"
#include "kinematics/jacobian.hpp"

namespace CLI {
class App;
}

namespace kinsynth::cli {

// Registers --data FILE (required) and --measure KIND, the options read by
// measurement_kind(); `relative_rig` says what this command does with a
// measuring system at an unknown place.
void add_measurement_file_options(CLI::App& command, std::string& data, std::string& measure,
                                  std::string_view relative_rig);

// The rig named by --measure, checked against what the file `data` holds
// (position or pose columns); empty `measure` means what the file holds,
// measured in the base frame. Throws CommandError.
MeasurementKind measurement_kind(const std::string& measure, Measurement in_file, const std::string& data);

}  // namespace kinsynth::cli
