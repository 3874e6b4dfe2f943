// The default scale a of a robust loss (robust_loss.hpp): measurements
// whose residual norm stays within a count fully, the rest are discounted.
//
// The noise per coordinate is estimated robustly as sigma = 1.4826 MAD of
// all residual coordinates (the median absolute deviation from their
// median; 1.4826 = 1 / Phi^-1(3/4) makes it sigma for normal noise, and a
// few outliers barely move it). For a measurement of d coordinates of that
// noise, r^T r / sigma^2 is chi-square with d degrees of freedom, so
// a = sigma sqrt(chi2_d(0.95)) keeps 95 % of clean measurements in the
// quadratic part of the loss. The quantile is Wilson and Hilferty's
// d (1 - 2/(9d) + z sqrt(2/(9d)))^3, z = 1.6449 (within 0.5 % for d = 3, 6).
#pragma once

#include <Eigen/Core>

namespace kinsynth {

struct RobustScale {
  double sigma = 0;  // 1.4826 MAD of the residual coordinates
  double scale = 0;  // a = sigma sqrt(chi2_d(0.95))
};

// From residuals with one measurement per column (d = rows). Throws
// InputError when there are none or they are all equal.
RobustScale robust_scale(const Eigen::MatrixXd& residuals);

// The p-quantile of chi-square with d degrees of freedom for the normal
// p-quantile z, by Wilson and Hilferty's cube-root approximation.
double chi_square_quantile(int d, double z);

}  // namespace kinsynth
