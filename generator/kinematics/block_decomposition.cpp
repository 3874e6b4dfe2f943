#include "kinematics/block_decomposition.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "kinematics/forward.hpp"
#include "kinsynth/runtime/so3.hpp"
#include "model/model_builder.hpp"

namespace kinsynth {
namespace {

double max_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

}  // namespace

double tidy_computed(double v) {
  if (std::abs(v) < 1e-15) return 0.0;
  const double tolerance = 4.0 * std::numeric_limits<double>::epsilon() * std::abs(v);
  // 15 digits: every decimal of at most 15 significant digits comes back
  // from its double unchanged (DBL_DIG), so a tidied value is its own tidy.
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof text, v, std::chars_format::general, 15);
  double decimal = 0;
  std::from_chars(text, end.ptr, decimal);
  return std::abs(decimal - v) <= tolerance ? decimal : v;
}

Eigen::Isometry3d compose_block(const BlockValues& v) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 6; ++k) t = t * elementary_transform(elementary_from_index(k), v[static_cast<std::size_t>(k)]);
  return t;
}

namespace {

Eigen::Matrix3d xyz_rotation(double a, double b, double c) {
  return Eigen::Matrix3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ()));
}

// Rx(a) for the a that, with Ry(b) Rz(c) for the given c, gives r: the angle of
// column 1 of r Rz(-c), as runtime::so3::xyz_angles takes it.
double x_angle_given(const Eigen::Matrix3d& r, double c) {
  const double sin_c = std::sin(c), cos_c = std::cos(c);
  return std::atan2(r(2, 0) * sin_c + r(2, 1) * cos_c, r(1, 0) * sin_c + r(1, 1) * cos_c);
}

// The multiple of pi/2 nearest to `angle`.
double nearest_right_angle(double angle) {
  constexpr double quarter_turn = std::numbers::pi / 2;
  return std::round(angle / quarter_turn) * quarter_turn;
}

}  // namespace

std::optional<double> nearby_right_angle(double angle, double cos_middle) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double right_angle = nearest_right_angle(angle);
  if (right_angle == angle || std::abs(angle - right_angle) > 16 * eps / std::max(cos_middle, eps)) return std::nullopt;
  return right_angle;
}

std::array<double, 3> xyz_angles(const Eigen::Matrix3d& r) {
  Eigen::Vector3d angles = runtime::so3::xyz_angles(r);
  // A URDF's rpy="0 1.5708 0" behind a joint about -x came back as
  // Rx(3.141592653556453) ... Rz(-3.33e-11): c is the right angle it is
  // within rounding of, and a follows from it, if the pair gives r as
  // closely as the computed one (+ 4 eps).
  if (const std::optional<double> c = nearby_right_angle(angles[2], std::hypot(r(0, 0), r(0, 1)))) {
    const double a = x_angle_given(r, *c);
    const double eps = std::numeric_limits<double>::epsilon();
    const double error = (xyz_rotation(a, angles[1], *c) - r).cwiseAbs().maxCoeff();
    const double computed_error = (xyz_rotation(angles[0], angles[1], angles[2]) - r).cwiseAbs().maxCoeff();
    if (error <= computed_error + 4 * eps) angles = Eigen::Vector3d(a, angles[1], *c);
  }
  // Pi written with 14 or 15 digits, as xacro and URDF writers print it
  // (3.14159265358979 is pi - 3.2e-15), means pi: an angle within 1e-14 of
  // a multiple of pi/2 is that multiple. Otherwise a mount with
  // rpy="3.14159265358979 0 0" above a joint about -z leaves Rx(-3.35e-15).
  for (double& angle : angles) angle = snap_right_angle(angle);
  return {tidy_computed(angles[0]), tidy_computed(angles[1]), tidy_computed(angles[2])};
}

double snap_right_angle(double angle) {
  const double right_angle = nearest_right_angle(angle);
  return std::abs(angle - right_angle) <= 1e-14 ? right_angle : angle;
}

BlockValues decompose_block(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  const double sin_b = std::clamp(r(0, 2), -1.0, 1.0);
  const double cos_b = std::hypot(r(0, 0), r(0, 1));
  if (cos_b < 1e-6)
    throw ModelError(fmt::format("a nominal block rotation has Ry = {:+.6g} deg, where Rx and Rz turn about the same "
                                 "axis; the [Tx Ty Tz Rx Ry Rz] block is degenerate there",
                                 std::atan2(sin_b, cos_b) * 180.0 / std::numbers::pi));
  const std::array<double, 3> angles = xyz_angles(r);
  const Eigen::Vector3d p = t.translation();
  BlockValues v{tidy_computed(p.x()), tidy_computed(p.y()), tidy_computed(p.z()), angles[0], angles[1], angles[2]};
  const double error = max_difference(compose_block(v), t);
  if (error > 1e-12)
    throw ModelError(fmt::format("block decomposition does not reproduce the nominal transform (error {:.3g})", error));
  return v;
}

BlockForm block_form(const Eigen::Isometry3d& t) {
  BlockForm form;
  const Eigen::Vector3d p = t.translation();
  const std::array<double, 3> angles = xyz_angles(t.linear());
  form.values = {tidy_computed(p.x()), tidy_computed(p.y()), tidy_computed(p.z()), 0.0, 0.0, 0.0};
  if (std::abs(angles[1]) <= euler_form_limit) {
    form.values[3] = angles[0];
    form.values[4] = angles[1];
    form.values[5] = angles[2];
  } else {
    for (int k = 0; k < 3; ++k) {
      if (angles[static_cast<std::size_t>(k)] == 0.0) continue;
      form.constant_axes.push_back({Motion::Rotation, static_cast<Axis>(k)});
      form.constant_angles.push_back(angles[static_cast<std::size_t>(k)]);
    }
  }
  Eigen::Isometry3d check = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 3; ++k) check = check * elementary_transform(elementary_from_index(k), form.values[static_cast<std::size_t>(k)]);
  for (std::size_t k = 0; k < form.constant_axes.size(); ++k)
    check = check * elementary_transform(form.constant_axes[k], form.constant_angles[k]);
  for (int k = 3; k < 6; ++k) check = check * elementary_transform(elementary_from_index(k), form.values[static_cast<std::size_t>(k)]);
  const double error = max_difference(check, t);
  if (error > 1e-12)
    throw ModelError(fmt::format("block decomposition does not reproduce the nominal transform (error {:.3g})", error));
  return form;
}

void append_block(ModelBuilder& builder, const Eigen::Isometry3d& t, int block) {
  const BlockForm form = block_form(t);
  for (int k = 0; k < 3; ++k) builder.add_parameter(elementary_from_index(k), block, form.values[static_cast<std::size_t>(k)]);
  for (std::size_t k = 0; k < form.constant_axes.size(); ++k)
    builder.add_constant(form.constant_axes[k], form.constant_angles[k]);
  for (int k = 3; k < 6; ++k) builder.add_parameter(elementary_from_index(k), block, form.values[static_cast<std::size_t>(k)]);
}

void append_constant_transform(ModelBuilder& builder, const Eigen::Isometry3d& t) {
  for (int k = 0; k < 3; ++k)
    if (const double v = tidy_computed(t.translation()[k]); v != 0.0)
      builder.add_constant({Motion::Translation, static_cast<Axis>(k)}, v);
  const std::array<double, 3> angles = xyz_angles(t.linear());
  for (int k = 0; k < 3; ++k)
    if (angles[static_cast<std::size_t>(k)] != 0.0)
      builder.add_constant({Motion::Rotation, static_cast<Axis>(k)}, angles[static_cast<std::size_t>(k)]);
}

}  // namespace kinsynth
