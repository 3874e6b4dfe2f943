#include "kinematics/resolution.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "kinematics/forward.hpp"

namespace kinsynth {

double characteristic_length(const Model& model, const Eigen::Vector3d& tool_point) {
  std::vector<Eigen::Isometry3d> frames;
  chain_frames(model, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.dof())), model.nominal_parameters(), frames);
  double size = 0.0;
  for (const Eigen::Isometry3d& f : frames) size = std::max(size, f.translation().norm());
  const Eigen::Isometry3d end = frames.empty() ? Eigen::Isometry3d::Identity() : frames.back();
  size = std::max(size, (end * tool_point).norm());
  return size > 0.0 ? size : 1.0;
}

double on_axis_tolerance(const Model& model, const Eigen::Vector3d& tool_point) {
  return resolvable_fraction * characteristic_length(model, tool_point);
}

ToolPointOnAxis snap_to_last_axis(const Model& model, const Eigen::Vector3d& tool_point) {
  ToolPointOnAxis out;
  out.point = tool_point;
  out.tolerance = on_axis_tolerance(model, tool_point);
  std::optional<std::size_t> last;
  for (std::size_t k = 0; k < model.factors.size(); ++k)
    if (model.factors[k].kind == Factor::Kind::Joint) last = k;
  if (!last || model.joints[model.factors[*last].index].type != JointType::Revolute) return out;
  out.joint = model.joints[model.factors[*last].index].variable;
  std::vector<Eigen::Isometry3d> frames;
  chain_frames(model, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.dof())), model.nominal_parameters(), frames);
  // The last axis is fixed in the end frame, so the distance is that of any configuration.
  const Eigen::Vector3d w = frames[*last].linear().col(static_cast<int>(model.factors[*last].motion.axis));
  const Eigen::Vector3d o = frames[*last].translation();
  const Eigen::Vector3d p = frames.back() * tool_point;
  const double distance = w.cross(p - o).norm();
  // Off the axis by more than rounding (1e-6 of the tolerance), but not resolvably.
  if (distance >= out.tolerance || distance <= resolvable_fraction * out.tolerance) return out;
  out.point = frames.back().inverse() * (o + w * w.dot(p - o));
  out.moved = distance;
  return out;
}

}  // namespace kinsynth
