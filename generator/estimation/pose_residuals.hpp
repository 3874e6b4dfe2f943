// The residual of every measurement before and after calibration, and the
// measurements the calibrated model does not explain.
//
// Standardised residuals: with W = diag(w_i) the loss's weights (the
// identity for plain least squares) and J the stacked identification
// Jacobian, the fitted residuals are r = (I - H) e for the hat matrix
// H = W^1/2 J (J^T W J)^-1 J^T W^1/2; coordinate j of measurement i has
// leverage h_jj = w_i J_j (J^T W J)^-1 J_j^T and variance sigma^2 (1 - h_jj).
// Its standardised residual is t_j = r_j / (sigma sqrt(1 - h_jj)), and the
// measurement's is the RMS of its coordinates', t_i = sqrt(sum_j t_j^2 / d).
// Under normal noise d t_i^2 is (close to) chi-square with d degrees of
// freedom, so t_i > 3 happens with probability 6e-6 for a position (d = 3)
// and 7e-10 for a pose (d = 6): a measurement beyond k = 3 is an outlier,
// not bad luck, even among thousands.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "estimation/least_squares.hpp"
#include "kinsynth/runtime/robust_loss.hpp"

namespace kinsynth {

struct MeasurementResidual {
  Eigen::VectorXd residual;      // measured - model (metres, radians)
  double norm = 0;               // |residual|
  Eigen::VectorXd standardized;  // t_j per coordinate; NaN when J_a is rank-deficient
  double standardized_rms = 0;   // t_i
  double weight = 1;             // w_i
};

// At `params` (all model parameters) with the weights of `loss`, for the
// noise level sigma.
std::vector<MeasurementResidual> standardized_residuals(const Model& model, Measurement m, const Observations& obs,
                                                        const Eigen::VectorXd& params, const runtime::RobustLoss& loss,
                                                        double sigma);

struct ResidualReport {
  double sigma = 0;  // the noise level both are standardised by (the fit's residual sigma)
  double outlier_k = 3;
  std::vector<MeasurementResidual> before, after;  // at the starting and at the estimated parameters
  std::vector<long> pose_numbers;                  // per measurement, its number in the file (Observations::pose_numbers)
  std::vector<long> outliers;                      // 0-based, after calibration t_i > outlier_k, largest first
  std::vector<long> largest;                       // 0-based, the (up to) five largest t_i after calibration
  // The fit's residuals are rounding (at_rounding_level): t then compares
  // roundings with each other, and no measurement is called an outlier.
  bool rounding_level = false;
};

// The sigma that measurements beyond outlier_k of it are named against:
// the fit's residual sigma, or 0 (none named) when the fit's residuals are
// rounding.
double outlier_sigma(const ResidualReport& report);

// Before: the start with plain weights (the loss is fitted to the
// estimate); after: the estimate with the fit's weights; both for the fit's
// residual sigma.
ResidualReport residual_report(const Model& model, Measurement m, const Observations& obs,
                               const Eigen::VectorXd& start, const EstimationSummary& fit, double outlier_k);

}  // namespace kinsynth
