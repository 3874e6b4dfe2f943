// One evaluation of each implementation at a given configuration, so that
// main() can check they compute the same thing before timing them: a fast
// wrong answer must not be reported as a speed-up.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "ratio_reporter.hpp"

namespace kinsynth::bench {

// Tool-point position, end rotation and the 6 x dof joint Jacobian of the
// tool point (position rows, then angular rows, base frame).
struct PoseAndJointJacobian {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
  Eigen::MatrixXd joint_jacobian;
};

// All at the nominal parameters (KDL knows no others).
PoseAndJointJacobian generic_pose_and_jacobian(const Eigen::VectorXd& q);
PoseAndJointJacobian generated_pose_and_jacobian(const Eigen::VectorXd& q);
// The generated code of puma560_nominal.kin, geometry folded into constants.
PoseAndJointJacobian generated_nominal_pose_and_jacobian(const Eigen::VectorXd& q);
// The batch entry point, all configurations in one call.
std::vector<PoseAndJointJacobian> generated_batch_pose_and_jacobian(const std::vector<Eigen::VectorXd>& qs);
bool kdl_available();
PoseAndJointJacobian kdl_pose_and_jacobian(const Eigen::VectorXd& q);
// The lean hand-written chain (lean_chain.hpp), and the generated code
// called with prepared parameters.
PoseAndJointJacobian lean_pose_and_jacobian(const Eigen::VectorXd& q);
PoseAndJointJacobian generated_prepared_pose_and_jacobian(const Eigen::VectorXd& q);

// 3 x free-parameter identification Jacobians of the tool position at the
// benchmarks' perturbed parameters.
Eigen::MatrixXd finite_difference_identification_jacobian(const Eigen::VectorXd& q);
Eigen::MatrixXd generic_identification_jacobian(const Eigen::VectorXd& q);
Eigen::MatrixXd generated_identification_jacobian(const Eigen::VectorXd& q);
std::vector<Eigen::MatrixXd> generated_batch_identification_jacobian(const std::vector<Eigen::VectorXd>& qs);
Eigen::MatrixXd generated_prepared_identification_jacobian(const Eigen::VectorXd& q);
Eigen::MatrixXd kdl_finite_difference_identification_jacobian(const Eigen::VectorXd& q);
// The lean chain's, and the tool point it computes on the way in g.
Eigen::MatrixXd lean_identification_jacobian(const Eigen::VectorXd& q, Eigen::Vector3d& g);
// The reduced model's tool point by the generic chain.
Eigen::Vector3d generic_reduced_position(const Eigen::VectorXd& q);

// Floors of the generated functions (floor_benchmarks.cpp): named
// "floor of <benchmark>", their sincos and flops at the measured costs.
std::vector<DerivedTime> generated_floors();

}  // namespace kinsynth::bench
