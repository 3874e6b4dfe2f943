#include "cli/measurement_kind.hpp"

#include <fmt/format.h>

#include "cli/command_error.hpp"

namespace kinsynth::cli {

void bind_measurement_file_options(CommandBuilder& command, std::string& data, std::string& measure) {
  command.bind({{"--data", &data}, {"--measure", &measure}});
}

MeasurementKind measurement_kind(const std::string& measure, Measurement in_file, const std::string& data) {
  if (measure.empty()) return in_file == Measurement::Pose ? MeasurementKind::Pose : MeasurementKind::Position;
  const auto kind = parse_measurement_name(measure);
  if (!kind)
    throw CommandError("--measure: unknown measurement '" + measure +
                       "' (expected position, pose, relative-position or relative-pose)");
  if (observed_quantity(*kind) != in_file)
    throw CommandError(fmt::format("--measure {}: the file {} holds {} measurements", measure, data,
                                   in_file == Measurement::Pose ? "pose" : "position"));
  return *kind;
}

}  // namespace kinsynth::cli
