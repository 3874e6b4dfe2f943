// The difference between a measurement and the model's prediction, in the
// coordinates of the identification Jacobian's rows.
#pragma once

#include <Eigen/Geometry>

namespace kinsynth::runtime {

// exp and log of rotations written as rotation vectors (axis times angle).
inline Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

inline Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// r = measured - predicted for positions. For orientations the difference
// of two rotation vectors is not a small rotation; the Jacobian's angular
// rows are defined by dR R^T = skew(d_omega) in the base frame, so the
// residual is the rotation vector of R_measured R_predicted^T.
template <int MeasurementSize>
void measurement_residual(const Eigen::Matrix<double, MeasurementSize, 1>& measured,
                          const Eigen::Matrix<double, MeasurementSize, 1>& predicted,
                          Eigen::Matrix<double, MeasurementSize, 1>& residual) {
  static_assert(MeasurementSize == 3 || MeasurementSize == 6, "position (3) or pose (6) measurements");
  residual.template head<3>() = measured.template head<3>() - predicted.template head<3>();
  if constexpr (MeasurementSize == 6) {
    const Eigen::Matrix3d R_measured = rotation_from_vector(measured.template tail<3>());
    const Eigen::Matrix3d R_predicted = rotation_from_vector(predicted.template tail<3>());
    residual.template tail<3>() = rotation_vector(R_measured * R_predicted.transpose());
  }
}

}  // namespace kinsynth::runtime
