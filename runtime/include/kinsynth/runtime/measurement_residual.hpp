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
    const Eigen::Matrix3d R_measured = so3::exp(measured.template tail<3>());
    const Eigen::Matrix3d R_predicted = so3::exp(predicted.template tail<3>());
    residual.template tail<3>() = so3::log(R_measured * R_predicted.transpose());
  }
}

}  // namespace kinsynth::runtime
