// The uncertainty of a least-squares estimate (paper section 6.2): the
// noise level its residual implies and the covariance of eq. (28) at the
// estimate.
#pragma once

#include <Eigen/Core>

#include "error/error.hpp"
#include "estimation/least_squares.hpp"
#include "model/model.hpp"

namespace kinsynth {

// `model` with the estimated values as its nominal values.
Model calibrated_model(const Model& model, const EstimationSummary& estimate);

struct EstimateUncertainty {
  double sigma = 0;            // noise per measured coordinate, sqrt(F / (rows - estimated)), F = sum r^2
  Eigen::MatrixXd covariance;  // of the estimated parameters, in EstimationSummary::estimated order
};

// sigma from the final cost with the degrees of freedom left by the
// estimated parameters (the unbiased estimate), then sigma^2 (J^T J)^-1 at
// the estimate. Throws InputError when the measured values do not
// outnumber the estimated parameters or when J^T J is singular.
EstimateUncertainty estimate_uncertainty(const Model& model, Measurement m, const Observations& observations,
                                         const EstimationSummary& estimate);

}  // namespace kinsynth
