#include "io/joint_table.hpp"

#include <fmt/format.h>

#include "kinematics/block_decomposition.hpp"
#include "kinematics/forward.hpp"
#include "model/model_builder.hpp"
#include "model/notation.hpp"
#include "io/urdf_export.hpp"

namespace kinsynth {

JointFrames joint_frames(const Model& model) {
  JointFrames out;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.dof()));
  const Eigen::VectorXd params = model.nominal_parameters();
  out.before.resize(model.dof());
  out.between.resize(model.dof());
  out.through.resize(model.dof());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity(), local = Eigen::Isometry3d::Identity();
  for (const Factor& f : model.factors) {
    if (f.kind == Factor::Kind::Joint) {
      out.before[f.index] = t;
      out.between[f.index] = local;
    }
    const Eigen::Isometry3d factor = elementary_transform(f.motion, factor_value(model, f, q, params));
    t = t * factor;
    local = local * factor;
    if (f.kind == Factor::Kind::Joint) {
      out.through[f.index] = local;
      local = Eigen::Isometry3d::Identity();
    }
  }
  out.end = t;
  out.tool = local;
  return out;
}

JointTable joint_table(const Model& model) {
  const JointFrames frames = joint_frames(model);
  JointTable table;
  table.robot = model.name;
  for (std::size_t i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints[i];
    JointTableRow row;
    row.name = j.variable;
    row.type = j.type;
    row.axis = j.axis;
    row.origin = frames.between[i];
    row.offset = model.parameters[j.offset].nominal;
    row.lower = j.lower;
    row.upper = j.upper;
    table.joints.push_back(row);
  }
  table.tool = frames.tool;
  table.tool_point = model.tool_point;
  return table;
}

Model model_from_joint_table(const JointTable& table) {
  ModelBuilder b(table.robot);
  for (const JointTableRow& row : table.joints) {
    append_constant_transform(b, row.origin);
    const Elementary e{row.type == JointType::Revolute ? Motion::Rotation : Motion::Translation, row.axis};
    b.set_limits(b.add_joint(e, row.name, row.offset), row.lower, row.upper);
  }
  append_constant_transform(b, table.tool);
  if (table.tool_point) b.set_tool_point(*table.tool_point);
  return std::move(b).build();
}

namespace {

// A double-quoted YAML scalar.
std::string yaml_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Origins and axes are computed from the model's transforms: written
// without their last ulps of rounding (tidy_computed), "0.775" and 0, not
// "0.7749999999999999" and "-1.1102230246251565e-16", as the URDF export.
std::string yaml_vector(const Eigen::Vector3d& v) {
  return "[" + format_number(tidy_computed(v.x())) + ", " + format_number(tidy_computed(v.y())) + ", " +
         format_number(tidy_computed(v.z())) + "]";
}

std::string yaml_origin(const Eigen::Isometry3d& t) {
  return "{xyz: " + yaml_vector(t.translation()) + ", rpy: " + yaml_vector(urdf_rpy(t.linear())) + "}";
}

}  // namespace

std::string joint_table_yaml(const Model& model) {
  const JointTable table = joint_table(model);
  std::string out;
  out += "# The end pose is T = O_1 M_1(q_1 + offset_1) ... O_n M_n(q_n + offset_n) T_tool: each origin O_i is\n";
  out += "# the constant transform from the frame after the previous joint to the frame of joint i (xyz in\n";
  out += "# metres; rpy in radians, R = Rz(yaw) Ry(pitch) Rx(roll) as in URDF); M_i turns about (revolute) or\n";
  out += "# moves along (prismatic) the joint's axis by q_i + offset_i (radians or metres).\n";
  out += "robot: " + yaml_string(table.robot.empty() ? std::string("robot") : table.robot) + "\n";
  out += "joints:\n";
  for (const JointTableRow& row : table.joints) {
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(static_cast<int>(row.axis));
    out += "  - name: " + yaml_string(row.name) + "\n";
    out += std::string("    type: ") + (row.type == JointType::Revolute ? "revolute" : "prismatic") + "\n";
    out += "    origin: " + yaml_origin(row.origin) + "\n";
    out += "    axis: " + yaml_vector(axis) + "\n";
    out += "    offset: " + format_number(row.offset) + "\n";
    out += "    limits: [" + format_number(row.lower) + ", " + format_number(row.upper) + "]\n";
  }
  out += "tool: " + yaml_origin(table.tool) + "\n";
  if (table.tool_point) out += "tool_point: " + yaml_vector(*table.tool_point) + "\n";
  return out;
}

}  // namespace kinsynth
