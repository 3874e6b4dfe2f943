#include "kinematics/resolution.hpp"

#include <algorithm>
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

}  // namespace kinsynth
