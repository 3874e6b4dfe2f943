#include "kinematics/jacobian.hpp"

#include <fmt/format.h>

#include "error/internal_error.hpp"
#include "kinematics/forward.hpp"

namespace kinsynth {
namespace {

void check_output(Eigen::Index rows, Eigen::Index cols, const Eigen::Ref<Eigen::MatrixXd>& out, const char* what) {
  KINSYNTH_ASSERT_INVARIANT(out.rows() == rows && out.cols() == cols,
                            fmt::format("the {} Jacobian is {} x {}, its output {} x {}", what, rows, cols, out.rows(),
                                        out.cols()));
}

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

// Every motion factor's column, written to the column `column_of` assigns
// it (or skipped when that is negative).
template <class ColumnOf>
void motion_columns(const Model& model, const VectorIn& q, const VectorIn& params, Measurement m,
                    Eigen::Ref<Eigen::MatrixXd> out, KinematicsWorkspace& ws, ColumnOf column_of) {
  chain_frames(model, q, params, ws.frames);
  out.setZero();
  const Eigen::Isometry3d end = ws.frames.empty() ? Eigen::Isometry3d::Identity() : ws.frames.back();
  const Eigen::Vector3d tool = end * model.tool_point_or_origin();
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    const Eigen::Index column = column_of(model.factors[k]);
    if (column >= 0) factor_column(ws.frames[k], model.factors[k].motion, tool, m, out.col(column));
  }
}

}  // namespace

void identification_jacobian(const Model& model, const VectorIn& q, const VectorIn& params, Measurement m,
                             Eigen::Ref<Eigen::MatrixXd> out, KinematicsWorkspace& ws) {
  check_output(measurement_rows(m), static_cast<Eigen::Index>(model.parameter_count()), out, "identification");
  // A joint factor's value is q + dq, so the joint's column is its offset's.
  motion_columns(model, q, params, m, out, ws, [&](const Factor& f) -> Eigen::Index {
    switch (f.kind) {
      case Factor::Kind::Parameter: return static_cast<Eigen::Index>(f.index);
      case Factor::Kind::Joint: return static_cast<Eigen::Index>(model.joints[f.index].offset);
      case Factor::Kind::Constant: return -1;
    }
    return -1;
  });
}

Eigen::MatrixXd identification_jacobian(const Model& model, const VectorIn& q, const VectorIn& params,
                                        Measurement m) {
  Eigen::MatrixXd out(measurement_rows(m), static_cast<Eigen::Index>(model.parameter_count()));
  KinematicsWorkspace ws;
  identification_jacobian(model, q, params, m, out, ws);
  return out;
}

void joint_jacobian(const Model& model, const VectorIn& q, const VectorIn& params, Measurement m,
                    Eigen::Ref<Eigen::MatrixXd> out, KinematicsWorkspace& ws) {
  check_output(measurement_rows(m), static_cast<Eigen::Index>(model.dof()), out, "joint");
  motion_columns(model, q, params, m, out, ws, [](const Factor& f) -> Eigen::Index {
    return f.kind == Factor::Kind::Joint ? static_cast<Eigen::Index>(f.index) : -1;
  });
}

Eigen::MatrixXd joint_jacobian(const Model& model, const VectorIn& q, const VectorIn& params, Measurement m) {
  Eigen::MatrixXd out(measurement_rows(m), static_cast<Eigen::Index>(model.dof()));
  KinematicsWorkspace ws;
  joint_jacobian(model, q, params, m, out, ws);
  return out;
}

MeasuredPose measured_pose(const Model& model, const VectorIn& q, const VectorIn& params) {
  const Eigen::Isometry3d end = forward_kinematics(model, q, params);
  return {end * model.tool_point_or_origin(), end.linear()};
}

}  // namespace kinsynth
