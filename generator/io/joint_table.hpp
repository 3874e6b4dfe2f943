// A model as a table of per-joint transforms, the form controllers take:
// T = O_1 M_1(q_1 + offset_1) O_2 M_2(q_2 + offset_2) ... O_n M_n(q_n + offset_n) T_tool,
// each O_i a constant origin (xyz, rpy as in URDF) from the frame after
// joint i-1 to the frame before joint i, M_i the motion about or along a
// coordinate axis.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "model/model.hpp"

namespace kinsynth {

struct JointTableRow {
  std::string name;
  JointType type = JointType::Revolute;
  Axis axis = Axis::Z;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  double offset = 0.0;
  double lower = 0.0, upper = 0.0;
};

struct JointTable {
  std::string robot;
  std::vector<JointTableRow> joints;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // frame after the last joint -> end frame
  std::optional<Eigen::Vector3d> tool_point;
};

// Frames of a model at q = 0 (its joint offsets at their nominal values).
struct JointFrames {
  std::vector<Eigen::Isometry3d> before;  // per joint: the product of the factors before its factor
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  // Products taken locally, from the factor after the previous joint's (or
  // the first factor). They are composed from the factors themselves, not
  // from the frames above (one frame's inverse times the next), whose
  // rounding grows with the distance from the base (about 1e-16 per metre),
  // so that an origin of plain translations comes out exact.
  std::vector<Eigen::Isometry3d> between;  // per joint: up to its factor
  std::vector<Eigen::Isometry3d> through;  // per joint: including its factor
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // after the last joint's factor
};
JointFrames joint_frames(const Model& model);

JointTable joint_table(const Model& model);
// The table back as a model of constants and joints (the offsets nominal
// values of the joint offsets); reproduces the forward kinematics.
Model model_from_joint_table(const JointTable& table);

std::string joint_table_yaml(const Model& model);

}  // namespace kinsynth

namespace kinsynth {

// Reads the YAML that joint_table_yaml() writes (yaml-cpp). Throws ModelError
// naming the file, line and column of what is missing or malformed.
Model load_joint_table_yaml(const std::string& path);
Model parse_joint_table_yaml(const std::string& text, const std::string& source);

bool is_yaml_path(const std::string& path);

}  // namespace kinsynth
