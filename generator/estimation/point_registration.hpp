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

// Minimises F = sum |g_i - mu R p_i - t|^2 (eq. 10). With fit_scale false
// mu stays 1 (a rigid registration). A reflection is never returned: when
// V U^T is one, the weakest singular pair is flipped. Throws
// InputError for fewer than three points, a column-count
// mismatch, non-finite points or points p that do not spread (all equal).
PointRegistration register_points(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& g, bool fit_scale);

}  // namespace kinsynth
