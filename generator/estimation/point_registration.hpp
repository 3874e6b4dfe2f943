// Closed-form best fit of one point set onto another (paper eq. 9-15):
// g_i = mu R p_i + t with R a rotation, by the SVD of the centred
// cross-covariance. The joint-axis identification fits a joint's images
// this way; relative rigs fit the nominal tool points onto the measured
// ones to find the measuring frame's placement.
#pragma once

#include <Eigen/Geometry>

#include "error/error.hpp"

namespace kinsynth {

struct PointRegistration {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // t
  double scale = 1.0;                                       // mu
  double rms_residual = 0.0;  // sqrt(F / m) at the optimum
  Eigen::Vector3d singular_values = Eigen::Vector3d::Zero();  // of S = sum p^ g^T (eq. 15)
};

// Minimises F = sum w_i |g_i - mu R p_i - t|^2 (eq. 10, weighted). With
// fit_scale false mu stays 1 (a rigid registration). The weights enter as
// weighted centroids and a weighted cross-covariance S = sum w_i p^ g^T,
// so the closed form stays exact; empty weights are all 1, and
// rms_residual is then sqrt(F / m), else sqrt(F / sum w_i). A reflection is
// never returned: when V U^T is one, the weakest singular pair is flipped.
// Throws InputError for fewer than three points, a column-count or
// weight-count mismatch, non-finite points, a weight not positive and
// finite, or points p that do not spread (all equal).
PointRegistration register_points(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& g, bool fit_scale,
                                  const Eigen::VectorXd& weights = {});

}  // namespace kinsynth
