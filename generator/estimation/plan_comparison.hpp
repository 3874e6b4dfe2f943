// Compares two measurement plans for the same model (paper section 7):
// the predicted standard deviation of every estimated parameter from the
// covariance (eq. 28), and the errors of repeated simulated identifications
// with measurement noise.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinematics/jacobian.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct PlanComparisonOptions {
  double sigma = 0.2e-3;          // measurement noise per coordinate, metres (radians for rotation rows)
  int experiments = 100;          // simulated identifications per plan
  double length_error = 1e-3;     // spread of the simulated true errors: metres...
  double angle_error = 1e-3;      // ...and radians
  std::uint64_t seed = 1;
};

struct PlanComparison {
  std::vector<std::string> names;  // the estimated (non-fixed) parameters
  Eigen::VectorXd predicted_a, predicted_b;  // sqrt(diag(cov)), eq. (28)
  Eigen::VectorXd rms_a, rms_b;              // RMS estimation error over the experiments
};

// Each experiment draws true parameter errors (normal, of the given
// spreads), simulates the plan's measurements with Gaussian noise, and
// identifies the parameters by Gauss-Newton from the nominal values. Both
// plans see the same true errors in each experiment.
PlanComparison compare_plans(const Model& model, Measurement m, const Eigen::MatrixXd& plan_a,
                             const Eigen::MatrixXd& plan_b, const PlanComparisonOptions& options);

}  // namespace kinsynth
