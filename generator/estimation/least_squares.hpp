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
  // Weighted least squares: the solver sees coordinate k of measurement i
  // as sqrt(weights[i]) * coordinate_scale[k] * r_ik. Empty means 1. The
  // weights are relative (the covariance carries the residuals' own scale
  // s^2): with coordinate_scale = sigma_position / sigma_coordinate the
  // position residuals stay metres, so a robust loss's scale stays a length.
  Eigen::VectorXd weights;           // per measurement, positive
  Eigen::VectorXd coordinate_scale;  // per coordinate, rows(measurement), positive
  // A further factor per coordinate and measurement, rows(measurement) x
  // m, positive, or empty: sigma_ref / sigma_ik from a file's per-row
  // sigma columns.
  Eigen::MatrixXd measurement_scale;
  // Per measurement, its number in the file it came from (1-based), so that
  // a subset (identify --holdout) names its poses as the file does; empty
  // means 1 .. m.
  std::vector<long> pose_numbers;
};

// The file's number of measurement i of `obs` (1-based).
long pose_number(const Observations& obs, Eigen::Index i);

// sqrt(weights[i]) * coordinate_scale * measurement_scale.col(i): what the
// solver multiplies coordinate k of measurement i's residual (and Jacobian
// row) by; `rows` coordinates, ones without weights.
Eigen::VectorXd coordinate_weights(const Observations& obs, Eigen::Index i, Eigen::Index rows);

// The residuals as the solver weighs them (Observations::weights and
// coordinate_scale applied to measurement_residuals), one per column.
Eigen::MatrixXd weighted_residuals(const Model& model, Measurement m, const Observations& obs,
                                   const Eigen::VectorXd& params);
// The same weights applied to residuals already computed (one per column).
Eigen::MatrixXd weighted_residuals(const Observations& obs, Eigen::MatrixXd residuals);

struct EstimationSummary {
  Eigen::VectorXd parameters;          // all model parameters, estimated ones updated
  std::vector<std::size_t> estimated;  // indices into Model::parameters
  runtime::IdentificationSummary solver;
  bool converged = false;              // solver.converged(): a verified optimum of full rank
  int iterations = 0;
  double initial_cost = 0;             // F = sum rho(r_i^T r_i) (eq. 18 for the squared loss)
  double final_cost = 0;
  runtime::RobustLoss loss;            // the loss that was minimised
  // sqrt(sum r^T r / coordinates) of the plain residuals, whatever the loss.
  double rms_before = 0, rms_after = 0;
  // s = sqrt(sum w_i r_i^T r_i / (coordinates - estimated)), w_i = rho'(s_i)
  // at the estimate (1 for the squared loss).
  double residual_sigma = 0;
  Eigen::VectorXd weights;             // w_i per measurement at the estimate
  // cov = s^2 (J^T W J)^-1 over the estimated parameters; empty when J_a
  // is rank-deficient.
  Eigen::MatrixXd covariance;
  // sigma_max / sigma_min of W^1/2 J_a with unit-norm columns at the
  // estimate (the singular values the rank rule decides on).
  double condition_number = 0;
  std::string message;
};

// Levenberg-Marquardt on the model's non-fixed parameters, from their
// nominal values or from `start` (all model parameters), minimising
// sum rho(r_i^T r_i) with the loss of `options`. For Pose, the orientation
// residual is the rotation vector of R_measured * R_model^T. Angles are
// kept in (-180 deg, 180 deg]. Throws InputError, naming the
// singular values, when the estimated parameters are not identifiable from
// these configurations at the start.
EstimationSummary estimate_parameters(const Model& model, Measurement m, const Observations& obs,
                                      const runtime::IdentificationOptions& options = {},
                                      const Eigen::VectorXd* start = nullptr);

// The residual measured - model of measurement i (tool point, then for Pose
// the rotation vector of R_measured R_model^T), and of all, one per column.
Eigen::VectorXd measurement_residual(const Model& model, Measurement m, const Observations& obs, Eigen::Index i,
                                     const Eigen::VectorXd& params);
Eigen::MatrixXd measurement_residuals(const Model& model, Measurement m, const Observations& obs,
                                      const Eigen::VectorXd& params);

// The stacked identification Jacobian over given configurations, columns of
// the model's non-fixed parameters.
Eigen::MatrixXd stacked_jacobian(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                 const Eigen::VectorXd& params);

// The upper-triangular R of a QR of J (R^T R = J^T J), the factor the
// covariance and the rank rule work from (kinsynth/runtime/covariance.hpp).
Eigen::MatrixXd triangular_factor(const Eigen::MatrixXd& J);

// cov = sigma^2 (J^T J)^-1 (eq. 28) for the non-fixed parameters at their
// nominal values. Throws InputError when J_a is rank-deficient.
Eigen::MatrixXd parameter_covariance(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                     double sigma);

// Whether residuals of RMS `rms` (SI) are rounding rather than noise: below
// 1e-10 of the measured coordinates' largest magnitude (at least 1 m or
// 1 rad), i.e. 0.1 nm over a metre-sized workspace, some 10^5 times the
// rounding of the kinematics in double and far below any measuring system.
// Noise-free (simulated) data end there; the noise statistics (robust
// scale, outlier test) then measure rounding and mean nothing.
bool at_rounding_level(double rms, const Observations& obs);

// An angle brought into (-pi, pi].
double wrapped_angle(double radians);

}  // namespace kinsynth
