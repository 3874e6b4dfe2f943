// The difference between a measurement and the model's prediction, in the
// coordinates of the identification Jacobian's rows.
#pragma once

#include <Eigen/Core>

#include "kinsynth/runtime/so3.hpp"

namespace kinsynth::runtime {

// r = measured - predicted for positions. For orientations the difference
// of two rotation vectors is not a small rotation; the Jacobian's angular
// rows are defined by dR R^T = skew(d_omega) in the base frame, so the
// residual is the rotation vector of R_measured R_predicted^T.
template <int MeasurementSize>
void measurement_residual(const Eigen::Matrix<double, MeasurementSize, 1>& measured,
                          const Eigen::Matrix<double, MeasurementSize, 1>& predicted,
                          Eigen::Matrix<double, MeasurementSize, 1>& residual) {
  static_assert(MeasurementSize == 3 || MeasurementSize == 6, "position (3) or pose (6) measurements");
  for (int k = 0; k < 3; ++k) residual[k] = measured[k] - predicted[k];
  if constexpr (MeasurementSize == 6) {
    const Eigen::Matrix3d R_measured = so3::exp(Eigen::Vector3d(measured[3], measured[4], measured[5]));
    const Eigen::Matrix3d R_predicted = so3::exp(Eigen::Vector3d(predicted[3], predicted[4], predicted[5]));
    // R_measured R_predicted^T as plain sums: an Eigen product here is
    // compiled by every user of the runtime, position-only ones included.
    Eigen::Matrix3d relative;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        relative(i, j) = R_measured(i, 0) * R_predicted(j, 0) + R_measured(i, 1) * R_predicted(j, 1) +
                         R_measured(i, 2) * R_predicted(j, 2);
    const Eigen::Vector3d w = so3::log(relative);
    for (int k = 0; k < 3; ++k) residual[3 + k] = w[k];
  }
}

}  // namespace kinsynth::runtime
