#include "model/model.hpp"

#include "model/model_builder.hpp"

namespace kinsynth {

char axis_letter(Axis a) {
  constexpr char letters[] = {'x', 'y', 'z'};  // in the order of Axis's values
  return letters[static_cast<int>(a)];
}

std::string elementary_name(Elementary e) {
  std::string s;
  s += e.motion == Motion::Translation ? 'T' : 'R';
  s += axis_letter(e.axis);
  return s;
}

int canonical_index(Elementary e) {
  return (e.motion == Motion::Translation ? 0 : 3) + static_cast<int>(e.axis);
}

Elementary elementary_from_index(int canonical) {
  return {canonical < 3 ? Motion::Translation : Motion::Rotation, static_cast<Axis>(canonical % 3)};
}

std::string_view role_name(ParameterRole role) {
  switch (role) {
    case ParameterRole::Base: return "base";
    case ParameterRole::Link: return "link";
    case ParameterRole::JointOffset: return "joint offset";
    case ParameterRole::Tool: return "tool";
  }
  return "?";
}

std::optional<std::size_t> Model::find_parameter(std::string_view n) const {
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i].name == n) return i;
  return std::nullopt;
}

std::optional<std::size_t> Model::find_joint(std::string_view v) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].variable == v) return i;
  return std::nullopt;
}

Eigen::VectorXd Model::nominal_parameters() const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(parameters.size()));
  for (std::size_t i = 0; i < parameters.size(); ++i) v[static_cast<Eigen::Index>(i)] = parameters[i].nominal;
  return v;
}

Eigen::Vector3d Model::tool_point_or_origin() const {
  return tool_point.value_or(Eigen::Vector3d::Zero());
}

std::vector<std::size_t> Model::free_parameters() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (!parameters[i].fixed) out.push_back(i);
  return out;
}

void assign_roles(Model& model) {
  std::optional<std::size_t> first_joint, last_joint;
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    if (model.factors[k].kind != Factor::Kind::Joint) continue;
    if (!first_joint) first_joint = k;
    last_joint = k;
  }
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    const Factor& f = model.factors[k];
    if (f.kind != Factor::Kind::Parameter) continue;
    ParameterRole role = ParameterRole::Link;
    if (!first_joint || k < *first_joint)
      role = ParameterRole::Base;
    else if (k > *last_joint)
      role = ParameterRole::Tool;
    model.parameters[f.index].role = role;
  }
  for (const Joint& j : model.joints) model.parameters[j.offset].role = ParameterRole::JointOffset;
}

}  // namespace kinsynth
