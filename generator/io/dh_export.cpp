#include "io/dh_export.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "kinematics/block_decomposition.hpp"
#include "kinematics/forward.hpp"
#include "kinematics/resolution.hpp"
#include "model/notation.hpp"
#include "io/joint_table.hpp"
#include "model/model_builder.hpp"

namespace kinsynth {
namespace {

struct Line {
  Eigen::Vector3d point, direction;
};

// Axes closer to parallel than this (radians) are parallel by design.
constexpr double kParallel = 1e-12;
// A common normal farther than this many arm sizes away marks axes as nearly
// parallel: the table's d or a would be ill-conditioned there.
constexpr double kFarNormal = 10.0;

Eigen::Isometry3d frame(const Eigen::Vector3d& origin, const Eigen::Vector3d& x_hint, const Eigen::Vector3d& z) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d x = (x_hint - z * z.dot(x_hint)).normalized();
  f.linear().col(0) = x;
  f.linear().col(2) = z;
  f.linear().col(1) = z.cross(x);
  f.translation() = origin;
  return f;
}

Eigen::Vector3d foot(const Line& l, const Eigen::Vector3d& p) {
  return l.point + l.direction * l.direction.dot(p - l.point);
}

// Unit vector perpendicular to z closest to `hint` (or to another axis when
// the hint is along z).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& z, const Eigen::Vector3d& hint) {
  Eigen::Vector3d x = hint - z * z.dot(hint);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();
  return x.normalized();
}

// x or -x, whichever is nearer `preferred` (x when they are perpendicular).
// A DH frame's x is fixed up to its sign where the axes it joins intersect
// or are parallel, and either sign gives a valid table (the other's a is
// negated, or its theta moved by pi); the model's own frame of the joint
// decides, so that a URDF written from a DH table (the Panda's, with
// alpha = -pi/2 and a = -0.0825) gives that table back, not one with
// theta = pi and the base turned by pi.
Eigen::Vector3d toward(const Eigen::Vector3d& x, const Eigen::Vector3d& preferred) {
  return x.dot(preferred) < 0 ? Eigen::Vector3d(-x) : x;
}

// The common normal of two lines: its unit direction x (exactly
// perpendicular to both, toward `preferred_x`), its feet and its signed
// length along x. For nearly parallel lines the feet are ill-conditioned
// (that is the point of Hayati's form), but on_b = on_a + length x keeps
// the frames consistent.
struct Normal {
  bool parallel = false;
  Eigen::Vector3d x, on_a, on_b;
};

Normal common_normal(const Line& a, const Line& b, const Eigen::Vector3d& preferred_x) {
  Normal n;
  const Eigen::Vector3d c = a.direction.cross(b.direction);
  if (c.norm() < kParallel) {
    n.parallel = true;
    return n;
  }
  n.x = toward(c.normalized(), preferred_x);
  const double length = n.x.dot(b.point - a.point);
  const Eigen::Vector3d w = b.point - a.point - length * n.x;
  const double cos_ab = a.direction.dot(b.direction);
  const double s = (a.direction.dot(w) - cos_ab * b.direction.dot(w)) / (1.0 - cos_ab * cos_ab);
  n.on_a = a.point + s * a.direction;
  n.on_b = n.on_a + length * n.x;
  return n;
}

struct Axes {
  std::vector<Line> lines;
  // Per axis, the x of the model's own frame of that joint (the axis after
  // its own in the cyclic order x, y, z): the sign a DH frame's x takes.
  std::vector<Eigen::Vector3d> preferred_x;
  std::vector<std::string> names;
  std::vector<JointType> types;
  JointFrames frames;
  double size = 1.0;
};

Axes joint_axes(const Model& model) {
  Axes a;
  a.frames = joint_frames(model);
  for (std::size_t i = 0; i < model.dof(); ++i) {
    const Eigen::Isometry3d& f = a.frames.before[i];
    const int axis = static_cast<int>(model.joints[i].axis);
    a.lines.push_back({f.translation(), f.linear().col(axis)});
    a.preferred_x.push_back(f.linear().col((axis + 1) % 3));
    a.names.push_back(model.joints[i].variable);
    a.types.push_back(model.joints[i].type);
  }
  a.size = characteristic_length(model, model.tool_point_or_origin());
  return a;
}

std::string constants_line(const Eigen::Isometry3d& t) {
  ModelBuilder b;
  append_constant_transform(b, t);
  const Model m = std::move(b).build();
  return m.factors.empty() ? std::string() : "chain " + format_chain(m) + "\n";
}

std::string limits_and_tool(const Model& model) {
  std::string out;
  for (const Joint& j : model.joints)
    out += "limits " + j.variable + " " + format_number(j.lower) + " " + format_number(j.upper) + "\n";
  if (model.tool_point)
    out += "tool " + format_number(model.tool_point->x()) + " " + format_number(model.tool_point->y()) + " " +
           format_number(model.tool_point->z()) + "\n";
  return out;
}

// Table entries without the rounding of the frames they come from (products
// in the base's coordinates): within 4 ulp of a decimal of 15 digits a value
// is that decimal, below 1e-15 it is 0 (tidy_computed), and an angle within
// 1e-14 of a multiple of pi/2 is that multiple (snap_right_angle). The
// Panda's d5 reads 0.384, not 0.3839999999999999, and its d2 0, not -1.9e-17.
double table_length(double v) { return tidy_computed(v); }
double table_angle(double v) { return tidy_computed(snap_right_angle(v)); }

double max_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

void require_model(const Model& model) {
  if (model.dof() == 0) throw DhExportError("a DH table needs at least one joint");
}

}  // namespace

std::string standard_dh_text(const Model& model) {
  require_model(model);
  const Axes ax = joint_axes(model);
  const std::size_t n = ax.lines.size();
  // Frame i has z along axis i+1 (i < n) and x along the common normal of axes i and i+1.
  std::vector<Eigen::Isometry3d> F(n + 1);
  {
    const Line& l = ax.lines[0];
    F[0] = frame(foot(l, Eigen::Vector3d::Zero()), perpendicular(l.direction, ax.preferred_x[0]), l.direction);
  }
  for (std::size_t i = 1; i < n; ++i) {
    const Line prev{F[i - 1].translation(), F[i - 1].linear().col(2)};
    const Line& next = ax.lines[i];
    const Normal cn = common_normal(prev, next, ax.preferred_x[i]);
    Eigen::Vector3d origin, x;
    if (cn.parallel) {
      origin = foot(next, prev.point);
      x = (origin - prev.point).norm() > 1e-12 * ax.size ? toward((origin - prev.point).normalized(), ax.preferred_x[i])
                                                          : perpendicular(next.direction, ax.preferred_x[i]);
    } else {
      origin = cn.on_b;
      const double far = (cn.on_a - prev.point).norm();
      if (far > kFarNormal * ax.size)
        throw DhExportError(fmt::format(
            "standard DH does not fit: the axes of {} and {} are parallel within {:.3g} rad, so their common normal "
            "lies {:.3g} m away and d{} would be {:.3g} m, changing by metres for micrometres of geometry; use "
            "--format mdh, which writes Hayati's beta for nearly parallel axes",
            ax.names[i - 1], ax.names[i], std::asin(std::min(1.0, prev.direction.cross(next.direction).norm())), far,
            i, prev.direction.dot(cn.on_a - prev.point)));
      x = cn.x;
    }
    F[i] = frame(origin, x, next.direction);
  }
  F[n] = F[n - 1];
  std::string table;
  for (std::size_t i = 1; i <= n; ++i) {
    const Eigen::Isometry3d M = F[i - 1].inverse() * F[i];
    const double theta = table_angle(std::atan2(M(1, 0), M(0, 0)));
    const double alpha = table_angle(std::atan2(M(2, 1), M(2, 2)));
    const double d = table_length(M(2, 3));
    const double a = table_length(M(0, 3) * std::cos(theta) + M(1, 3) * std::sin(theta));
    const Eigen::Isometry3d check = elementary_transform({Motion::Rotation, Axis::Z}, theta) *
                                    elementary_transform({Motion::Translation, Axis::Z}, d) *
                                    elementary_transform({Motion::Translation, Axis::X}, a) *
                                    elementary_transform({Motion::Rotation, Axis::X}, alpha);
    if (max_difference(check, M) > 1e-12 * std::max(1.0, ax.size))
      throw DhExportError(fmt::format("standard DH: the frames of {} do not take DH form (error {:.3g})",
                                      ax.names[i - 1], max_difference(check, M)));
    table += fmt::format("   {} {} {} {} {} {}\n", ax.names[i - 1], ax.types[i - 1] == JointType::Revolute ? "R" : "P",
                         format_number(a), format_number(alpha), format_number(d), format_number(theta));
  }
  std::string out = "# " + (model.name.empty() ? std::string("model") : model.name) +
                    " as a standard Denavit-Hartenberg table (a, alpha, d, theta in metres and radians),\n"
                    "# with the constant base and tool transforms around it.\n";
  if (!model.name.empty()) out += "robot " + model.name + "\n";
  out += constants_line(F[0]);
  out += "dh standard\n#  joint type a alpha d theta\n" + table + "end\n";
  out += constants_line(F[n].inverse() * ax.frames.end);
  return out + limits_and_tool(model);
}

std::string modified_dh_text(const Model& model) {
  require_model(model);
  const Axes ax = joint_axes(model);
  const std::size_t n = ax.lines.size();
  // Frame i (1..n) has z along axis i and x along the common normal of axes
  // i and i+1; frame 0 is frame 1 at q = 0. A nearly parallel pair (i, i+1)
  // gets Hayati's form: frame i+1's origin is where axis i+1 meets the plane
  // through frame i's origin perpendicular to axis i, reached by Tx(a) and
  // tilted by Rx(alpha) Ry(beta); its d is then the offset along the new axis.
  std::vector<Eigen::Isometry3d> F(n + 1);
  std::vector<bool> hayati(n + 1, false);  // hayati[i]: the step from frame i to i+1
  Eigen::Vector3d start = foot(ax.lines[0], Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Line& l = ax.lines[i];
    const Eigen::Vector3d& preferred = ax.preferred_x[i];
    Eigen::Vector3d origin = start, x;
    if (i + 1 < n) {
      const Line& next = ax.lines[i + 1];
      const Normal cn = common_normal(l, next, preferred);
      if (!cn.parallel && (cn.on_a - start).norm() > kFarNormal * ax.size) {
        hayati[i + 1] = true;
        x = perpendicular(l.direction, preferred);
        // The next start: axis i+1 meets the plane through `origin` perpendicular to axis i.
        const double t = l.direction.dot(origin - next.point) / l.direction.dot(next.direction);
        start = next.point + t * next.direction;
        const Eigen::Vector3d step = start - origin;
        if (step.norm() > 1e-12 * ax.size) x = toward(step.normalized(), preferred);
      } else if (cn.parallel) {
        const Eigen::Vector3d to_next = foot(next, origin) - origin;
        x = to_next.norm() > 1e-12 * ax.size ? toward(to_next.normalized(), preferred) : perpendicular(l.direction, preferred);
        start = foot(next, origin);
      } else {
        origin = cn.on_a;
        x = cn.x;
        start = cn.on_b;
      }
    } else {
      x = perpendicular(l.direction, preferred);
    }
    F[i + 1] = frame(origin, x, l.direction);
  }
  F[0] = F[1];
  std::string chain, table, notes;
  bool any_hayati = false;
  for (std::size_t i = 1; i <= n; ++i) {
    const Eigen::Isometry3d M = F[i - 1].inverse() * F[i];
    const std::string& q = ax.names[i - 1];
    const bool revolute = ax.types[i - 1] == JointType::Revolute;
    const int b = static_cast<int>(i) - 1;
    double alpha = 0, beta = 0, theta = 0, a = 0, d = 0;
    Eigen::Isometry3d check;
    if (hayati[i - 1] && i >= 2) {
      // Rx(alpha) Tx(a) Ry(beta) Rz(theta) Tz(d): the translation is a x + d z
      // with z the new axis, which is nearly the old one.
      const Eigen::Matrix3d R = M.linear();
      const Eigen::Vector3d z = R.col(2), p = M.translation();
      d = (p.y() * z.y() + p.z() * z.z()) / (z.y() * z.y() + z.z() * z.z());
      a = p.x() - d * z.x();
      beta = table_angle(std::asin(std::clamp(R(0, 2), -1.0, 1.0)));
      alpha = table_angle(std::atan2(-R(1, 2), R(2, 2)));
      theta = table_angle(std::atan2(-R(0, 1), R(0, 0)));
      d = table_length(d);
      a = table_length(a);
      check = elementary_transform({Motion::Rotation, Axis::X}, alpha) *
              elementary_transform({Motion::Translation, Axis::X}, a) *
              elementary_transform({Motion::Rotation, Axis::Y}, beta) *
              elementary_transform({Motion::Rotation, Axis::Z}, theta) *
              elementary_transform({Motion::Translation, Axis::Z}, d);
      any_hayati = true;
      notes += fmt::format("# the axes of {} and {} are nearly parallel: Hayati's Ry{} = {} rad instead of a d\n",
                           ax.names[i - 2], q, b, format_number(beta));
    } else {
      // R = Rx(alpha) Rz(theta): R(1,2) = -sin alpha, R(2,2) = cos alpha.
      alpha = table_angle(std::atan2(-M(1, 2), M(2, 2)));
      theta = table_angle(std::atan2(-M(0, 1), M(0, 0)));
      a = table_length(M(0, 3));
      d = table_length(-std::sin(alpha) * M(1, 3) + std::cos(alpha) * M(2, 3));
      check = elementary_transform({Motion::Rotation, Axis::X}, alpha) *
              elementary_transform({Motion::Translation, Axis::X}, a) *
              elementary_transform({Motion::Rotation, Axis::Z}, theta) *
              elementary_transform({Motion::Translation, Axis::Z}, d);
    }
    if (max_difference(check, M) > 1e-12 * std::max(1.0, ax.size))
      throw DhExportError(fmt::format("modified DH: the frames of {} do not take the table's form (error {:.3g})", q,
                                      max_difference(check, M)));
    table += fmt::format("   {} {} {} {} {} {}\n", q, revolute ? "R" : "P", format_number(a), format_number(alpha),
                         format_number(d), format_number(theta));
    // The same row as factors: [Rx Tx (Ry)]_{i-1} Rz(q_i) [Tz]_i, or with the
    // stroke Tz(q_i) and Rz_{i-1} = theta for a prismatic joint.
    std::string pre = fmt::format("Rx{} = {}\nTx{} = {}\n", b, format_number(alpha), b, format_number(a));
    std::string members = "Rx Tx";
    if (hayati[i - 1] && i >= 2) {
      members += " Ry";
      pre += fmt::format("Ry{} = {}\n", b, format_number(beta));
    }
    if (revolute) {
      chain += fmt::format("chain [{}]_{} Rz({}) [Tz]_{}\n", members, b, q, i);
      pre += fmt::format("d{} = {}\nTz{} = {}\n", q, format_number(theta), i, format_number(d));
    } else {
      chain += fmt::format("chain [{} Rz]_{} Tz({})\n", members, b, q);
      pre += fmt::format("Rz{} = {}\nd{} = {}\n", b, format_number(theta), q, format_number(d));
    }
    notes += pre;
  }
  std::string out = "# " + (model.name.empty() ? std::string("model") : model.name) +
                    " as a modified (Craig) Denavit-Hartenberg table (a, alpha, d, theta in metres and radians),\n"
                    "# with the constant base and tool transforms around it.\n";
  if (!model.name.empty()) out += "robot " + model.name + "\n";
  out += constants_line(F[0]);
  if (!any_hayati) {
    out += "dh modified\n#  joint type a alpha d theta\n" + table + "end\n";
  } else {
    out += "# Rows as factors, Rx(alpha) Tx(a) [Ry(beta)] Rz(theta + q) Tz(d):\n" + chain;
    out += notes;
  }
  out += constants_line(F[n].inverse() * ax.frames.end);
  return out + limits_and_tool(model);
}

}  // namespace kinsynth
