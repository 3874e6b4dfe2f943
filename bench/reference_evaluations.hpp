// One evaluation of each implementation at a given configuration, so that
// main() can check they compute the same thing before timing them: a fast
// wrong answer must not be reported as a speed-up.
#pragma once

#include <vector>

#include <Eigen/Core>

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

// 3 x free-parameter identification Jacobians of the tool position at the
// benchmarks' perturbed parameters.
Eigen::MatrixXd finite_difference_identification_jacobian(const Eigen::VectorXd& q);
Eigen::MatrixXd generic_identification_jacobian(const Eigen::VectorXd& q);
Eigen::MatrixXd generated_identification_jacobian(const Eigen::VectorXd& q);
std::vector<Eigen::MatrixXd> generated_batch_identification_jacobian(const std::vector<Eigen::VectorXd>& qs);

}  // namespace kinsynth::bench
