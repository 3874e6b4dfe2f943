// Closed-form best fit of one point set onto another (paper eq. 9-15), the
// runtime's (kinsynth/runtime/point_registration.hpp) with its refusals
// as the tool's input errors. The joint-axis identification fits a joint's
// images this way; relative rigs fit the nominal tool points onto the
// measured ones to find the measuring frame's placement.
#pragma once

#include <Eigen/Core>

#include "error/error.hpp"
#include "kinsynth/runtime/point_registration.hpp"

namespace kinsynth {

using PointRegistration = runtime::PointRegistration;

// Minimises F = sum w_i |g_i - mu R p_i - t|^2 (eq. 10, weighted); with
// fit_scale false mu stays 1 (a rigid registration). Empty weights are all
// 1. Throws InputError for fewer than three points, a column-count or
// weight-count mismatch, non-finite points, a weight not positive and
// finite, or points p that do not spread (all equal).
PointRegistration register_points(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& g, bool fit_scale,
                                  const Eigen::VectorXd& weights = {});

}  // namespace kinsynth
