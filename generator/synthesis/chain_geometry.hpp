// The nominal geometry the synthesis rules reason about: the line of every
// joint axis and of every parameter's elementary motion, in the base frame at
// q = 0 and nominal parameter values.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "model/model.hpp"

namespace kinsynth {

// A line (rotation) or a direction (translation).
struct MotionLine {
  Motion motion = Motion::Rotation;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       // on the line (rotations)
};

struct ChainGeometry {
  // blocks[k]: the parameters between joint k and joint k+1 in chain order
  // (k = 0: before the first joint; k = dof: after the last).
  std::vector<std::vector<std::size_t>> blocks;
  std::vector<MotionLine> parameter_line;  // per parameter; joint offsets get their joint's line
  std::vector<MotionLine> joint_line;      // per joint
  Eigen::Vector3d tool_point = Eigen::Vector3d::Zero();
  // Below this distance (metres) two parallel lines count as the same line:
  // the one on-axis rule, on_axis_tolerance() of kinematics/resolution.hpp.
  double coincidence_tolerance = 0.0;
};

ChainGeometry nominal_chain_geometry(const Model& model);

// Tolerance of the parallel / perpendicular decisions on unit vectors (the
// sine or cosine of the angle). Nominal geometry comes from files that write
// angles with 5 to 10 digits (a URDF's rpy="0 1.570796325 0" is 1.8e-9 rad,
// "1.5708" 3.7e-6 rad from a right angle), so 1e-5 separates "parallel or
// perpendicular by design" from a real inclination (degrees). Each
// reduction is then checked numerically by its rank proof, so a decision
// taken on a nearly exact angle cannot pass off a wrong model.
inline constexpr double axis_tolerance = 1e-5;

bool are_parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
bool are_perpendicular(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace kinsynth
