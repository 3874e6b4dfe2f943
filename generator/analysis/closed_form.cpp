#include "analysis/closed_form.hpp"

#include <algorithm>

#include "kinematics/forward.hpp"
#include "kinematics/resolution.hpp"

namespace kinsynth {
namespace {

// Distance from the tool point to the axis line of joint factor k.
double axis_distance(const std::vector<Eigen::Isometry3d>& frames, std::size_t k, Axis axis,
                     const Eigen::Vector3d& tool_in_base) {
  const Eigen::Vector3d w = frames[k].linear().col(static_cast<int>(axis));
  return w.cross(tool_in_base - frames[k].translation()).norm();
}

}  // namespace

std::vector<std::string> trailing_axes_through_point(const Model& model, const Eigen::Vector3d& tool_point,
                                                     const Eigen::MatrixXd& configurations,
                                                     std::vector<double>* distances) {
  const double tolerance = on_axis_tolerance(model, tool_point);
  std::vector<std::size_t> joint_factors;
  for (std::size_t k = 0; k < model.factors.size(); ++k)
    if (model.factors[k].kind == Factor::Kind::Joint) joint_factors.push_back(k);
  const Eigen::VectorXd params = model.nominal_parameters();
  std::vector<bool> through(joint_factors.size(), true);
  std::vector<double> farthest(joint_factors.size(), 0.0);
  std::vector<Eigen::Isometry3d> frames;
  for (Eigen::Index s = 0; s < configurations.cols(); ++s) {
    chain_frames(model, configurations.col(s), params, frames);
    const Eigen::Vector3d tool = (frames.empty() ? Eigen::Isometry3d::Identity() : frames.back()) * tool_point;
    for (std::size_t i = 0; i < joint_factors.size(); ++i) {
      const Factor& f = model.factors[joint_factors[i]];
      const double d = axis_distance(frames, joint_factors[i], f.motion.axis, tool);
      farthest[i] = std::max(farthest[i], d);
      if (d >= tolerance) through[i] = false;
    }
  }
  std::vector<std::string> out;
  for (std::size_t i = joint_factors.size(); i-- > 0;) {
    const Joint& j = model.joints[model.factors[joint_factors[i]].index];
    if (j.type != JointType::Revolute || !through[i]) break;
    out.push_back(j.variable);
    if (distances) distances->push_back(farthest[i]);
  }
  return out;
}

ClosedForm closed_form(const Model& model, MeasurementKind kind, const Eigen::Vector3d& tool_point,
                       const Eigen::MatrixXd& configurations) {
  ClosedForm f;
  for (const Joint& j : model.joints) (j.type == JointType::Revolute ? f.revolute : f.prismatic)++;
  const int r = f.revolute, p = f.prismatic;
  if (observed_quantity(kind) == Measurement::Position) {
    f.singular_joints = trailing_axes_through_point(model, tool_point, configurations, &f.singular_distances);
    f.on_axis_tolerance = on_axis_tolerance(model, tool_point);
    f.singular = static_cast<int>(f.singular_joints.size());
  }
  const int s = f.singular;
  switch (kind) {
    case MeasurementKind::Pose:
      f = {"N", "6 + 4r + 2p", "section 5.1", 6 + 4 * r + 2 * p, r, p, 0, {}, {}, 0.0};
      break;
    case MeasurementKind::Position:
      f.name = "N_p", f.expression = "3 + 4r + 2p - 2s", f.source = "eq. (20)", f.value = 3 + 4 * r + 2 * p - 2 * s;
      break;
    case MeasurementKind::RelativePose:
      f = {"N_r", "4r + 2p", "eq. (22)", 4 * r + 2 * p, r, p, 0, {}, {}, 0.0};
      break;
    case MeasurementKind::RelativePosition:
      f.name = "N_rp", f.expression = "4r + 2p - 3 - 2s", f.source = "eq. (24)", f.value = 4 * r + 2 * p - 3 - 2 * s;
      break;
  }
  return f;
}

}  // namespace kinsynth
