#include "report/describe.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "kinsynth/runtime/so3.hpp"

namespace kinsynth {

std::string format_value(double v, Motion dimension) {
  if (dimension == Motion::Translation) return fmt::format("{:.6g} m", v);
  return fmt::format("{:.6g} rad ({:.6g} deg)", v, v * 180.0 / std::numbers::pi);
}

std::string describe_model(const Model& model) {
  std::string out;
  out += fmt::format("# {} joints, {} parameters ({} fixed)\n", model.dof(), model.parameter_count(),
                     model.parameter_count() - model.free_parameters().size());
  out += "# joints:\n";
  for (const Joint& j : model.joints) {
    const Motion dim = j.type == JointType::Revolute ? Motion::Rotation : Motion::Translation;
    out += fmt::format("#   {:<6} {:<9} about/along {}  offset {}  limits [{}, {}]\n", j.variable,
                       j.type == JointType::Revolute ? "revolute" : "prismatic", axis_letter(j.axis),
                       model.parameters[j.offset].name, format_value(j.lower, dim), format_value(j.upper, dim));
  }
  for (ParameterRole role : {ParameterRole::Base, ParameterRole::Link, ParameterRole::JointOffset, ParameterRole::Tool}) {
    std::string line;
    int count = 0;
    for (const Parameter& p : model.parameters) {
      if (p.role != role) continue;
      ++count;
      line += fmt::format("#   {:<6} {}{}\n", p.name, format_value(p.nominal, p.motion.motion),
                          p.fixed ? "  fixed" : "");
    }
    out += fmt::format("# {} parameters ({}):\n{}", role_name(role), count, line);
  }
  if (model.tool_point) {
    const auto& t = *model.tool_point;
    out += fmt::format("# tool point: ({:.6g}, {:.6g}, {:.6g}) m in the end frame\n", t.x(), t.y(), t.z());
  }
  return out;
}

namespace {

// Rounding leaves -1e-17 where 0 is meant; at six decimals print it as 0,
// not "-0.000000".
double shown(double v) { return std::abs(v) < 5e-7 ? 0.0 : v; }

}  // namespace

Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& r) {
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

std::string describe_pose(const Eigen::Isometry3d& pose) {
  std::string out = "transform:\n";
  const Eigen::Matrix4d m = pose.matrix().unaryExpr([](double v) { return shown(v); });
  for (int r = 0; r < 4; ++r)
    out += fmt::format("  [{:>12.6f} {:>12.6f} {:>12.6f} {:>12.6f}]\n", m(r, 0), m(r, 1), m(r, 2), m(r, 3));
  const Eigen::Vector3d p = pose.translation().unaryExpr([](double v) { return shown(v); });
  out += fmt::format("position: x = {:.6f} m, y = {:.6f} m, z = {:.6f} m\n", p.x(), p.y(), p.z());
  const Eigen::Vector3d w = runtime::so3::log(pose.linear());
  const double angle = w.norm();
  // No rotation has every axis; show the x axis, as for an identity AngleAxis.
  const Eigen::Vector3d axis = angle > 0 ? Eigen::Vector3d(w / angle) : Eigen::Vector3d::UnitX();
  out += fmt::format("rotation: angle {:.6f} deg about ({:.6f}, {:.6f}, {:.6f})\n",
                     angle * 180.0 / std::numbers::pi, shown(axis.x()), shown(axis.y()), shown(axis.z()));
  const Eigen::Vector3d rpy = roll_pitch_yaw(pose.linear());
  constexpr double deg = 180.0 / std::numbers::pi;
  out += fmt::format("roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)): {:.6f} {:.6f} {:.6f} deg\n",
                     shown(rpy[0] * deg), shown(rpy[1] * deg), shown(rpy[2] * deg));
  return out;
}

}  // namespace kinsynth
