// Analytic identification and joint Jacobians by differential transforms.
//
// Rows: for Measurement::Pose, 3 rows of tool-point position then 3 rows of
// orientation as a small rotation vector, both in the base frame
// (dR * R^T = skew(d_omega)); for Measurement::Position, the 3 position rows
// of the tool point. The tool point is Model::tool_point_or_origin().
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "kinematics/forward.hpp"
#include "model/model.hpp"

namespace kinsynth {

enum class Measurement { Pose, Position };

inline Eigen::Index measurement_rows(Measurement m) { return m == Measurement::Pose ? 6 : 3; }

// Reusable storage so that repeated evaluations do not allocate.
struct KinematicsWorkspace {
  std::vector<Eigen::Isometry3d> frames;
};

// `q` has dof() entries and `params` parameter_count() entries (see
// VectorIn: a column of a matrix is taken in place); wrong sizes, of the
// inputs or of `out`, throw InternalError.

// J_out_params: one column per parameter of the model, in Model::parameters
// order (fixed parameters included: callers select the columns they need).
// `out` must be measurement_rows(m) x parameter_count().
void identification_jacobian(const Model& model, const VectorIn& q, const VectorIn& params, Measurement m,
                             Eigen::Ref<Eigen::MatrixXd> out, KinematicsWorkspace& ws);
Eigen::MatrixXd identification_jacobian(const Model& model, const VectorIn& q, const VectorIn& params,
                                        Measurement m);

// J_out_q: one column per joint. `out` must be measurement_rows(m) x dof().
void joint_jacobian(const Model& model, const VectorIn& q, const VectorIn& params, Measurement m,
                    Eigen::Ref<Eigen::MatrixXd> out, KinematicsWorkspace& ws);
Eigen::MatrixXd joint_jacobian(const Model& model, const VectorIn& q, const VectorIn& params, Measurement m);

// The measured quantity g(f(q, params)): tool-point position, and for Pose
// the end-frame rotation as well.
struct MeasuredPose {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
};
MeasuredPose measured_pose(const Model& model, const VectorIn& q, const VectorIn& params);

}  // namespace kinsynth
