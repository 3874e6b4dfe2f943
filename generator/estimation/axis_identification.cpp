#include "estimation/axis_identification.hpp"

#include <stdexcept>


#include "error/error.hpp"
#include "estimation/point_registration.hpp"
#include "kinematics/block_decomposition.hpp"
#include "kinematics/forward.hpp"
#include "model/model_builder.hpp"

namespace kinsynth {

IdentifiedAxis identify_axis(const AxisObservations& obs) {
  const auto m = static_cast<Eigen::Index>(obs.q.size());
  if (m < 3) throw InputError("axis identification needs at least three readings");
  if (obs.points.cols() != m)
    throw InputError("axis identification: " + std::to_string(obs.points.cols()) +
                     " points for " + std::to_string(m) + " joint readings");
  const bool revolute = obs.type == JointType::Revolute;
  Eigen::Matrix3Xd p(3, m);
  for (Eigen::Index i = 0; i < m; ++i) p.col(i) = axis_image(obs.type, obs.q[static_cast<std::size_t>(i)], obs.radius_guess);
  // A circle needs three distinct readings: with two, the centred images
  // are collinear and the plane of the circle, hence the axis, is free.
  const Eigen::Matrix3Xd pc = p.colwise() - p.rowwise().mean();
  if (pc.squaredNorm() < 1e-24) throw InputError("axis identification: the joint readings do not move the joint");
  if (revolute) {
    const Eigen::Matrix2d spread = pc.topRows<2>() * pc.topRows<2>().transpose();
    if (spread.determinant() <= 1e-12 * spread.trace() * spread.trace())
      throw InputError("axis identification: a revolute joint needs at least three distinct readings");
  }
  // eq. (11)-(15), with the scale mu absorbing the error of the radius guess.
  const PointRegistration fit = register_points(p, obs.points, true);
  Eigen::Matrix3d R = fit.rotation;
  if (!revolute) {
    // Collinear images leave the rotation about the line free; fix it so
    // that the frame is well defined (x as close as possible to the
    // measuring frame's x).
    const Eigen::Vector3d z = R.col(2);
    Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z * z.x();
    if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z * z.y();
    x.normalize();
    R.col(0) = x;
    R.col(1) = z.cross(x);
    // The line's direction is unchanged, so mu and t stay optimal.
  }
  const double mu = fit.scale;
  const Eigen::Vector3d t = fit.translation;

  IdentifiedAxis out;
  out.frame.linear() = R;
  out.frame.translation() = t;
  out.scale = mu;
  out.radius = revolute ? mu * obs.radius_guess : 0.0;
  const Eigen::Matrix3Xd residual = (obs.points - mu * R * p).colwise() - t;
  out.rms_residual = std::sqrt(residual.squaredNorm() / static_cast<double>(m));
  return out;
}

Eigen::Vector3d axis_image(JointType type, double q, double radius) {
  return type == JointType::Revolute ? Eigen::Vector3d(radius * std::cos(q), radius * std::sin(q), 0.0)
                                     : Eigen::Vector3d(0.0, 0.0, q);
}

Model model_from_axes(const std::vector<IdentifiedAxis>& axes, const Model& joints,
                      const Eigen::Vector3d& tool_point_at_rest, const Eigen::VectorXd& rest,
                      const std::string& name) {
  if (axes.empty() || axes.size() != joints.dof())
    throw InputError("model_from_axes: one identified axis per joint is needed");
  if (rest.size() != 0 && rest.size() != static_cast<Eigen::Index>(axes.size()))
    throw InputError("model_from_axes: one rest reading per joint is needed");
  ModelBuilder b(name);
  Eigen::Isometry3d previous = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < axes.size(); ++i) {
    // eq. (16): the constant transform from the previous axis frame to this one.
    append_block(b, previous.inverse() * axes[i].frame, static_cast<int>(i));
    const Joint& joint = joints.joints[i];
    const Elementary e{joint.type == JointType::Revolute ? Motion::Rotation : Motion::Translation, Axis::Z};
    b.set_limits(b.add_joint(e, joint.variable), joint.lower, joint.upper);
    // R(q - r) = R(q) R(-r): the next block starts from the frame turned
    // back by the rest reading.
    const double r = rest.size() ? rest[static_cast<Eigen::Index>(i)] : 0.0;
    previous = axes[i].frame * elementary_transform(e, r);
  }
  b.set_tool_point(previous.inverse() * tool_point_at_rest);
  return std::move(b).build();
}

}  // namespace kinsynth
