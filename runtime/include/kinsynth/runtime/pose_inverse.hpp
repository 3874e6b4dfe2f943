// Pose measurements the other way round: a camera on the flange reports the
// fixed target it sees in its own frame, the measuring frame in the end
// frame, where a relative-pose model predicts the end frame in the
// measuring frame. The inverse of each measured pose turns one into the
// other: the target is then the measuring frame, the camera the tool.
// The tool's `--inverse-poses` reads files through the same function.
#pragma once

#include <Eigen/Core>

#include "kinsynth/runtime/so3.hpp"

namespace kinsynth::runtime {

// A pose (p, r): position, then rotation vector, as measurements hold it.
// Its inverse is (-R^T p, -r) with R = exp(r); exact to rounding (the
// product of the two is the identity to 1e-16 of their size).
inline Eigen::Matrix<double, 6, 1> inverse_pose(const Eigen::Matrix<double, 6, 1>& pose) {
  const Eigen::Vector3d r = pose.tail<3>();
  Eigen::Matrix<double, 6, 1> inverse;
  inverse.head<3>() = -(so3::exp(r).transpose() * pose.head<3>());
  inverse.tail<3>() = -r;
  return inverse;
}

// Every column of a 6 x m matrix of poses, in place.
template <class Derived>
void invert_pose_columns(Eigen::MatrixBase<Derived>& poses) {
  static_assert(Derived::RowsAtCompileTime == 6 || Derived::RowsAtCompileTime == Eigen::Dynamic,
                "poses have six rows: x, y, z, rx, ry, rz");
  eigen_assert(poses.rows() == 6);
  for (Eigen::Index i = 0; i < poses.cols(); ++i) poses.col(i) = inverse_pose(poses.col(i));
}

}  // namespace kinsynth::runtime
