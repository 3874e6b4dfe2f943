#include "analysis/complete_model.hpp"

#include "kinematics/block_decomposition.hpp"
#include "kinematics/forward.hpp"
#include "model/model_builder.hpp"

namespace kinsynth {
namespace {

void add_block(ModelBuilder& builder, const Eigen::Isometry3d& nominal, int block) {
  append_block(builder, nominal, block);
}

}  // namespace

Model complete_model(const Model& nominal) {
  ModelBuilder builder(nominal.name);
  const Eigen::VectorXd params = nominal.nominal_parameters();
  const Eigen::VectorXd q_zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nominal.dof()));
  // Everything between two joint factors, at nominal values, is one rigid
  // transform; it becomes one six-parameter block.
  Eigen::Isometry3d between = Eigen::Isometry3d::Identity();
  int block = 0;
  for (const Factor& f : nominal.factors) {
    if (f.kind != Factor::Kind::Joint) {
      between = between * elementary_transform(f.motion, factor_value(nominal, f, q_zero, params));
      continue;
    }
    try {
      add_block(builder, between, block);
    } catch (const ModelError& e) {
      throw ModelError("complete model of " + nominal.name + ", block " + std::to_string(block) + ": " + e.what());
    }
    between = Eigen::Isometry3d::Identity();
    const Joint& joint = nominal.joints[f.index];
    const std::size_t j =
        builder.add_joint(f.motion, joint.variable, nominal.parameters[joint.offset].nominal, false);
    builder.set_limits(j, joint.lower, joint.upper);
    block = static_cast<int>(j) + 1;
  }
  try {
    add_block(builder, between, block);
  } catch (const ModelError& e) {
    throw ModelError("complete model of " + nominal.name + ", block " + std::to_string(block) + ": " + e.what());
  }
  if (nominal.tool_point) builder.set_tool_point(*nominal.tool_point);
  return std::move(builder).build();
}

}  // namespace kinsynth
