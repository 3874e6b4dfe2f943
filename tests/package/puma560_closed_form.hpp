// The PUMA-560's forward kinematics written out from its standard
// Denavit-Hartenberg table, independently of kinsynth's model and parser,
// as the reference the consumer project's output is checked against.
#pragma once

#include <array>

#include <Eigen/Geometry>

namespace kinsynth::testing {

// Tool point in the base frame and end-frame rotation; `tool_z` is the
// tool point's distance along axis 6.
struct Puma560Pose {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
};
Puma560Pose puma560_closed_form(const std::array<double, 6>& q, double tool_z);

}  // namespace kinsynth::testing
