#include "analysis/measurement.hpp"

#include <array>
#include <utility>

namespace kinsynth {
namespace {

constexpr std::array<std::pair<MeasurementKind, std::string_view>, 4> kNames{{
    {MeasurementKind::Pose, "pose"},
    {MeasurementKind::Position, "position"},
    {MeasurementKind::RelativePose, "relative-pose"},
    {MeasurementKind::RelativePosition, "relative-position"},
}};

}  // namespace

std::string_view measurement_name(MeasurementKind kind) {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "?";
}

std::optional<MeasurementKind> parse_measurement_name(std::string_view name) {
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

}  // namespace kinsynth
