// Refinement of geometric parameters by nonlinear least squares (paper
// section 5.3, eq. 18-19) on the numeric model, and their covariance
// (section 6.2, eq. 28), with the one solver, covariance and rank rule of
// kinsynth/runtime (the same as the runtime on generated code and as the
// analysis).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "error/error.hpp"
#include "kinematics/jacobian.hpp"
#include "kinsynth/runtime/identification_options.hpp"
#include "kinsynth/runtime/identification_summary.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct Observations {
  Eigen::MatrixXd configurations;  // dof x m
  Eigen::MatrixXd measured;        // rows(measurement) x m: tool point, then rotation vector for Pose
};

struct EstimationSummary {
  Eigen::VectorXd parameters;          // all model parameters, estimated ones updated
  std::vector<std::size_t> estimated;  // indices into Model::parameters
  runtime::IdentificationSummary solver;
  bool converged = false;              // solver.converged(): a verified optimum of full rank
  int iterations = 0;
  double initial_cost = 0;             // F = sum of squared residuals (eq. 18)
  double final_cost = 0;
  double rms_before = 0, rms_after = 0;  // sqrt(F / coordinates)
  double residual_sigma = 0;             // sqrt(F / (coordinates - estimated))
  // cov = s^2 (J^T J)^-1 over the estimated parameters, s = residual_sigma;
  // empty when J_a is rank-deficient.
  Eigen::MatrixXd covariance;
  std::string message;
};

// Levenberg-Marquardt from the model's nominal values on its non-fixed
// parameters. For Pose, the orientation residual is the rotation vector of
// R_measured * R_model^T. Angles are kept in (-180 deg, 180 deg]. Throws
// InputError, naming the singular values, when the estimated
// parameters are not identifiable from these configurations at the start.
EstimationSummary estimate_parameters(const Model& model, Measurement m, const Observations& obs,
                                      const runtime::IdentificationOptions& options = {});

// The stacked identification Jacobian over given configurations, columns of
// the model's non-fixed parameters.
Eigen::MatrixXd stacked_jacobian(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                 const Eigen::VectorXd& params);

// cov = sigma^2 (J^T J)^-1 (eq. 28) for the non-fixed parameters at their
// nominal values. Throws InputError when J_a is rank-deficient.
Eigen::MatrixXd parameter_covariance(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                     double sigma);

// An angle brought into (-pi, pi].
double wrapped_angle(double radians);

}  // namespace kinsynth
