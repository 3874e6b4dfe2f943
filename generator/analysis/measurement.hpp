// What a measuring rig observes of the tool: the paper's g() of eq. (1).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "kinematics/jacobian.hpp"

namespace kinsynth {

enum class MeasurementKind {
  Pose,              // full pose of the end frame (tool point position + orientation)
  Position,          // position of the tool point only
  RelativePose,      // pose in a measuring frame whose placement is unknown and constant
  RelativePosition,  // position in such a frame
};

struct MeasurementSpec {
  MeasurementKind kind = MeasurementKind::Pose;
  // Overrides the model's tool point for this measurement.
  std::optional<Eigen::Vector3d> tool_point;
};

// "pose", "position", "relative-pose", "relative-position"
std::string_view measurement_name(MeasurementKind kind);
// nullopt for an unknown name.
std::optional<MeasurementKind> parse_measurement_name(std::string_view name);

inline bool is_relative(MeasurementKind k) {
  return k == MeasurementKind::RelativePose || k == MeasurementKind::RelativePosition;
}
inline Measurement observed_quantity(MeasurementKind k) {
  return k == MeasurementKind::Pose || k == MeasurementKind::RelativePose ? Measurement::Pose
                                                                          : Measurement::Position;
}

}  // namespace kinsynth
