// Refinement of geometric parameters by nonlinear least squares (paper
// section 5.3, eq. 18-19) on the numeric model, and their covariance
// (section 6.2, eq. 28).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinematics/jacobian.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct Observations {
  Eigen::MatrixXd configurations;  // dof x m
  Eigen::MatrixXd measured;        // rows(measurement) x m: tool point, then rotation vector for Pose
};

struct EstimationSummary {
  Eigen::VectorXd parameters;      // all model parameters, estimated ones updated
  std::vector<std::size_t> estimated;  // indices into Model::parameters
  int iterations = 0;
  double initial_cost = 0;         // 0.5 * |residual|^2
  double final_cost = 0;
  bool converged = false;
  std::string message;
};

// Levenberg-Marquardt (damped Gauss-Newton, eq. 19) from the nominal values
// on the model's non-fixed parameters.
// For Pose, the orientation residual is the rotation vector of
// R_measured * R_model^T. Converges when the step is below `step_tolerance`
// relative to the parameter norm (plus 1e-12 absolute). Throws
// std::invalid_argument when the normal matrix is singular (the parameter
// set is not identifiable from these configurations). Converges also when
// an accepted step lowers the cost by less than 1e-9 relative.
EstimationSummary estimate_parameters(const Model& model, Measurement m, const Observations& obs,
                                      int max_iterations = 20, double step_tolerance = 1e-12);

// The stacked identification Jacobian over given configurations, columns of
// the model's non-fixed parameters.
Eigen::MatrixXd stacked_jacobian(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                 const Eigen::VectorXd& params);

// cov = sigma^2 (J^T J)^-1 (eq. 28) for the non-fixed parameters.
Eigen::MatrixXd parameter_covariance(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                     double sigma);

}  // namespace kinsynth
