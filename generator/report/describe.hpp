// Plain-text blocks shared by the commands' reports.
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "model/model.hpp"

namespace kinsynth {

// The model's joints and its parameters grouped by role, each line
// prefixed with "# " so that the text stays a valid model file.
std::string describe_model(const Model& model);

// A 4x4 homogeneous matrix, then position and rotation (matrix, axis-angle
// and roll-pitch-yaw about fixed x, y, z).
std::string describe_pose(const Eigen::Isometry3d& pose);

// (roll, pitch, yaw) with R = Rz(yaw) Ry(pitch) Rx(roll), about fixed x,
// y, z; pitch within [-90, 90] deg.
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& rotation);

// A value in the parameter's own unit: "0.4318 m" or "1.5708 rad (90 deg)".
std::string format_value(double v, Motion dimension);

}  // namespace kinsynth
