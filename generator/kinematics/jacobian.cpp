#include "kinematics/jacobian.hpp"

#include "kinematics/forward.hpp"

namespace kinsynth {
namespace {

// Column of one factor's motion: the frame right after the factor carries
// the factor's axis; a rotation moves the tool point about that axis through
// the frame's origin, a translation moves it along the axis.
void factor_column(const Eigen::Isometry3d& frame, Elementary e, const Eigen::Vector3d& tool,
                   Measurement m, Eigen::Ref<Eigen::VectorXd> col) {
  const Eigen::Vector3d w = frame.linear().col(static_cast<int>(e.axis));
  if (e.motion == Motion::Translation) {
    col.head<3>() = w;
    if (m == Measurement::Pose) col.tail<3>().setZero();
  } else {
    col.head<3>() = w.cross(tool - frame.translation());
    if (m == Measurement::Pose) col.tail<3>() = w;
  }
}

}  // namespace

void identification_jacobian(const Model& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& params, Measurement m,
                             Eigen::Ref<Eigen::MatrixXd> out, KinematicsWorkspace& ws) {
  chain_frames(model, q, params, ws.frames);
  out.setZero();
  const Eigen::Isometry3d end =
      ws.frames.empty() ? Eigen::Isometry3d::Identity() : ws.frames.back();
  const Eigen::Vector3d tool = end * model.tool_point_or_origin();
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    const Factor& f = model.factors[k];
    if (f.kind == Factor::Kind::Constant) continue;
    const std::size_t column =
        f.kind == Factor::Kind::Parameter ? f.index : model.joints[f.index].offset;
    factor_column(ws.frames[k], f.motion, tool, m, out.col(static_cast<Eigen::Index>(column)));
  }
}

Eigen::MatrixXd identification_jacobian(const Model& model, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& params, Measurement m) {
  Eigen::MatrixXd out(measurement_rows(m), static_cast<Eigen::Index>(model.parameter_count()));
  KinematicsWorkspace ws;
  identification_jacobian(model, q, params, m, out, ws);
  return out;
}

void joint_jacobian(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& params,
                    Measurement m, Eigen::Ref<Eigen::MatrixXd> out, KinematicsWorkspace& ws) {
  chain_frames(model, q, params, ws.frames);
  out.setZero();
  const Eigen::Isometry3d end =
      ws.frames.empty() ? Eigen::Isometry3d::Identity() : ws.frames.back();
  const Eigen::Vector3d tool = end * model.tool_point_or_origin();
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    const Factor& f = model.factors[k];
    if (f.kind != Factor::Kind::Joint) continue;
    factor_column(ws.frames[k], f.motion, tool, m, out.col(static_cast<Eigen::Index>(f.index)));
  }
}

Eigen::MatrixXd joint_jacobian(const Model& model, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& params, Measurement m) {
  Eigen::MatrixXd out(measurement_rows(m), static_cast<Eigen::Index>(model.dof()));
  KinematicsWorkspace ws;
  joint_jacobian(model, q, params, m, out, ws);
  return out;
}

MeasuredPose measured_pose(const Model& model, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& params) {
  const Eigen::Isometry3d end = forward_kinematics(model, q, params);
  return {end * model.tool_point_or_origin(), end.linear()};
}

}  // namespace kinsynth
