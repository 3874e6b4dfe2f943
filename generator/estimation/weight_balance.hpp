// Whether the weights of pose measurements match the data's noise.
//
// A pose measurement mixes metres and radians, and the fit compares them
// through the weights (--position-sigma and --orientation-sigma, or 1 m
// against 1 rad when none are given). When the weights are right, the
// weighted position and orientation residuals spread alike; when one of the
// sigmas is off, they do not, the fit leans on the coordinates it
// over-trusts, and a robust loss's one scale is wrong for both (too tight
// for the ones that are noisier than declared, so that it discounts good
// measurements). Each spread is 1.4826 MAD (robust_scale.hpp), so a few
// outliers do not move it.
#pragma once

#include <optional>

#include <Eigen/Core>

namespace kinsynth {

struct WeightBalance {
  double position_sigma = 0;     // 1.4826 MAD of the position residual coordinates, m
  double orientation_sigma = 0;  // ... of the orientation residual coordinates, rad
  // Weighted orientation spread over weighted position spread: 1 when the
  // weights match the noise.
  double ratio = 1;
};

// From the residuals of pose measurements (6 rows: x, y, z, then the
// rotation vector; one column per measurement) and the same residuals
// weighted as the fit weighs them, at an estimate of `parameters` values.
// Empty when the rows are not 6 or there is too little redundancy to read
// the spreads from: a fit of p parameters to 6m coordinates shrinks the
// residuals unevenly between the two kinds until 6m - p is well above p,
// so at least half the coordinates must be left over (6m - p >= 3m).
std::optional<WeightBalance> weight_balance(const Eigen::MatrixXd& residuals, const Eigen::MatrixXd& weighted,
                                            Eigen::Index parameters);

// The ratio beyond which (or below whose inverse) the weights are reported
// as not matching: the spreads' sampling error is a few per cent at the
// redundancy above, so a factor of 2 is a real mismatch.
inline constexpr double weight_balance_limit = 2.0;

}  // namespace kinsynth
