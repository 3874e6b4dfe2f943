#include "model/model_builder.hpp"

#include <utility>

namespace kinsynth {

std::string block_member_name(Elementary e, int block) {
  return elementary_name(e) + std::to_string(block);
}

ModelBuilder::ModelBuilder(std::string name) { model_.name = std::move(name); }

std::size_t ModelBuilder::add_parameter(Elementary e, int block, double nominal, bool fixed) {
  std::string name = block_member_name(e, block);
  if (!parameter_names_.insert(name).second) throw ModelError("duplicate parameter name '" + name + "'");
  Parameter p;
  p.name = std::move(name);
  p.motion = e;
  p.block = block;
  p.nominal = nominal;
  p.fixed = fixed;
  model_.parameters.push_back(std::move(p));
  std::size_t index = model_.parameters.size() - 1;
  model_.factors.push_back({Factor::Kind::Parameter, e, index, 0.0});
  return index;
}

std::size_t ModelBuilder::add_joint(Elementary e, const std::string& variable, double offset_nominal,
                                    bool offset_fixed) {
  std::string offset_name = "d" + variable;
  if (joint_variables_.contains(variable)) throw ModelError("duplicate joint variable '" + variable + "'");
  if (parameter_names_.contains(offset_name))
    throw ModelError("joint offset name '" + offset_name + "' is already a parameter");
  joint_variables_.insert(variable);
  parameter_names_.insert(offset_name);
  Joint j;
  j.variable = variable;
  j.type = e.motion == Motion::Rotation ? JointType::Revolute : JointType::Prismatic;
  j.axis = e.axis;
  if (j.type == JointType::Revolute) {
    j.lower = -default_revolute_limit;
    j.upper = default_revolute_limit;
  } else {
    j.lower = default_prismatic_lower;
    j.upper = default_prismatic_upper;
  }
  Parameter offset;
  offset.name = std::move(offset_name);
  offset.motion = e;
  offset.block = static_cast<int>(model_.joints.size()) + 1;
  offset.role = ParameterRole::JointOffset;
  offset.nominal = offset_nominal;
  offset.fixed = offset_fixed;
  model_.parameters.push_back(std::move(offset));
  j.offset = model_.parameters.size() - 1;
  model_.joints.push_back(std::move(j));
  std::size_t index = model_.joints.size() - 1;
  model_.factors.push_back({Factor::Kind::Joint, e, index, 0.0});
  return index;
}

void ModelBuilder::add_constant(Elementary e, double value) {
  model_.factors.push_back({Factor::Kind::Constant, e, 0, value});
}

void ModelBuilder::set_limits(std::size_t joint, double lower, double upper) {
  model_.joints.at(joint).lower = lower;
  model_.joints.at(joint).upper = upper;
}

void ModelBuilder::set_tool_point(const Eigen::Vector3d& p) { model_.tool_point = p; }

void ModelBuilder::set_name(std::string name) { model_.name = std::move(name); }

Model ModelBuilder::build() && {
  assign_roles(model_);
  return std::move(model_);
}

}  // namespace kinsynth
