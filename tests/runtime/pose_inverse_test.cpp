// inverse_pose against the inverse of the homogeneous matrix, near-zero
// and near-pi rotations included.
#include <doctest/doctest.h>

#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "kinsynth/runtime/pose_inverse.hpp"

using namespace kinsynth::runtime;

namespace {

Eigen::Matrix4d homogeneous(const Eigen::VectorXd& pose) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = so3::exp(pose.tail<3>());
  t.topRightCorner<3, 1>() = pose.head<3>();
  return t;
}

}  // namespace

TEST_CASE("inverse_pose gives each pose's inverse; twice gives the poses back") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix<double, 6, Eigen::Dynamic> poses(6, 40);
  for (Eigen::Index i = 0; i < poses.cols(); ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    // Angles from 0 through 1e-9 to just below pi.
    const double angle = i == 0 ? 0.0 : i == 1 ? 1e-9 : i == 2 ? std::numbers::pi - 1e-9 : 3.0 * std::abs(u(rng));
    poses.col(i) << 2 * u(rng), 2 * u(rng), 2 * u(rng), angle * axis;
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> inverted = poses;
  invert_pose_columns(inverted);
  for (Eigen::Index i = 0; i < poses.cols(); ++i) {
    CAPTURE(i);
    // T * T^-1 = I, to rounding of products of size 2.
    const Eigen::Matrix4d product = homogeneous(poses.col(i)) * homogeneous(inverted.col(i));
    CHECK((product - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff() < 1e-14);
  }
  invert_pose_columns(inverted);
  CHECK((inverted - poses).cwiseAbs().maxCoeff() < 1e-14);
}
