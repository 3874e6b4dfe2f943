// Built instead of kdl_benchmarks.cpp when Orocos KDL is not installed: the
// KDL comparison is then reported as not measured.
#include "reference_evaluations.hpp"

namespace kinsynth::bench {

bool kdl_available() { return false; }

PoseAndJointJacobian kdl_pose_and_jacobian(const Eigen::VectorXd&) { return {}; }

Eigen::MatrixXd kdl_finite_difference_identification_jacobian(const Eigen::VectorXd&) { return {}; }

}  // namespace kinsynth::bench
