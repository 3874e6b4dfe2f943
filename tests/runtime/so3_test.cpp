// The SO(3) module against independent references: Eigen's AngleAxis for
// exp, the round trips exp(log(R)) = R and log(exp(w)) = w, central finite
// differences for the four Jacobians, and the edges of the rotation vector:
// angle 0, angles below the series threshold, and angles at and near pi
// about axes along, between and away from the coordinate axes.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "kinsynth/runtime/so3.hpp"

namespace so3 = kinsynth::runtime::so3;

namespace {

constexpr double pi = std::numbers::pi;

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

std::vector<Eigen::Vector3d> test_axes() {
  return {Eigen::Vector3d::UnitX(),
          Eigen::Vector3d::UnitY(),
          Eigen::Vector3d::UnitZ(),
          -Eigen::Vector3d::UnitZ(),
          Eigen::Vector3d(1, 1, 0).normalized(),
          Eigen::Vector3d(1, -1, 1).normalized(),
          Eigen::Vector3d(-0.2, 0.9, 0.4).normalized(),
          Eigen::Vector3d(1e-9, 0, 1).normalized()};
}

// Rotation vectors of every size the module treats differently: zero, below
// and above the series threshold, ordinary, past 120 degrees (the log's
// symmetric branch) and just below pi.
std::vector<Eigen::Vector3d> test_vectors() {
  std::vector<Eigen::Vector3d> out{Eigen::Vector3d::Zero()};
  for (const Eigen::Vector3d& n : test_axes())
    for (double angle : {1e-12, 1e-8, 0.99e-5, 1.01e-5, 1e-3, 0.5, 2.0, 2.1, 3.0, pi - 1e-6, pi - 1e-9}) out.push_back(angle * n);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(0.0, pi - 1e-3);
  for (int i = 0; i < 50; ++i) out.push_back(angle(rng) * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized());
  return out;
}

Eigen::Matrix3d angle_axis(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace

TEST_CASE("hat(w) v is the cross product w x v") {
  const Eigen::Vector3d w(0.3, -1.2, 2.0);
  const Eigen::Vector3d v(-0.7, 0.1, 0.5);
  CHECK(max_abs(so3::hat(w) * v - w.cross(v)) == 0.0);
}

TEST_CASE("exp is Eigen's angle-axis rotation, orthonormal, at every angle including 0") {
  for (const Eigen::Vector3d& w : test_vectors()) {
    INFO("w = " << w.transpose());
    const Eigen::Matrix3d R = so3::exp(w);
    CHECK(max_abs(R - angle_axis(w)) < 1e-15 * 4);
    CHECK(max_abs(R.transpose() * R - Eigen::Matrix3d::Identity()) < 1e-15 * 4);
    CHECK(R.determinant() == doctest::Approx(1.0).epsilon(1e-14));
  }
  CHECK(so3::exp(Eigen::Vector3d::Zero()) == Eigen::Matrix3d::Identity());
}

TEST_CASE("log(exp(w)) = w for |w| < pi, to relative precision near 0") {
  for (const Eigen::Vector3d& w : test_vectors()) {
    INFO("w = " << w.transpose());
    const Eigen::Vector3d back = so3::log(so3::exp(w));
    // Near pi the entries of R carry rounding of 1e-16; the angle from
    // atan2 and the axis from the symmetric part keep that size.
    CHECK((back - w).norm() <= 1e-14 + 1e-14 * w.norm());
    if (w.norm() > 0 && w.norm() < 1e-4) CHECK((back - w).norm() <= 1e-15 * w.norm());
  }
  CHECK(so3::log(Eigen::Matrix3d::Identity()) == Eigen::Vector3d::Zero());
}

TEST_CASE("exp(log(R)) = R, also at angle pi where w and -w are both logs") {
  std::vector<Eigen::Matrix3d> rotations;
  for (const Eigen::Vector3d& w : test_vectors()) rotations.push_back(angle_axis(w));
  for (const Eigen::Vector3d& n : test_axes()) {
    rotations.push_back(angle_axis(pi * n));
    rotations.push_back(angle_axis(-pi * n));
    rotations.push_back(2.0 * n * n.transpose() - Eigen::Matrix3d::Identity());  // exactly pi, built without sine
  }
  for (const Eigen::Matrix3d& R : rotations) {
    INFO("R =\n" << R);
    const Eigen::Vector3d w = so3::log(R);
    CHECK(w.norm() <= pi * (1 + 1e-15));  // angle times a unit axis: one rounding above pi at most
    CHECK(max_abs(so3::exp(w) - R) < 1e-14);
  }
}

TEST_CASE("at angle pi the log has angle pi about the rotation's axis, up to sign") {
  for (const Eigen::Vector3d& n : test_axes())
    for (double sign : {1.0, -1.0}) {
      INFO("axis = " << n.transpose() << ", sign " << sign);
      const Eigen::Vector3d w = so3::log(angle_axis(sign * pi * n));
      CHECK(w.norm() == doctest::Approx(pi).epsilon(1e-15));
      CHECK(std::abs(w.normalized().dot(n)) == doctest::Approx(1.0).epsilon(1e-15));
    }
}

TEST_CASE("the Jacobians of exp and log match central finite differences") {
  // Step 1e-6: the central difference's truncation error is ~h^2 = 1e-12
  // times third derivatives of order 1, its rounding ~1e-16 / h = 1e-10.
  constexpr double h = 1e-6;
  constexpr double tolerance = 1e-8;
  for (const Eigen::Vector3d& w : test_vectors()) {
    if (w.norm() > pi - 1e-3) continue;  // log jumps at pi, so differences across it do not converge
    INFO("w = " << w.transpose());
    const Eigen::Matrix3d R = so3::exp(w);
    Eigen::Matrix3d J_left;
    Eigen::Matrix3d J_right;
    Eigen::Matrix3d J_left_inverse;
    Eigen::Matrix3d J_right_inverse;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(i);
      // exp(w + d) = exp(J_l d) exp(w) = exp(w) exp(J_r d)
      J_left.col(i) = (so3::log(so3::exp(w + d) * R.transpose()) - so3::log(so3::exp(w - d) * R.transpose())) / (2 * h);
      J_right.col(i) = (so3::log(R.transpose() * so3::exp(w + d)) - so3::log(R.transpose() * so3::exp(w - d))) / (2 * h);
      // log(exp(d) R) = log(R) + J_l^-1 d, log(R exp(d)) = log(R) + J_r^-1 d
      J_left_inverse.col(i) = (so3::log(so3::exp(d) * R) - so3::log(so3::exp(-d) * R)) / (2 * h);
      J_right_inverse.col(i) = (so3::log(R * so3::exp(d)) - so3::log(R * so3::exp(-d))) / (2 * h);
    }
    CHECK(max_abs(so3::left_jacobian(w) - J_left) < tolerance);
    CHECK(max_abs(so3::right_jacobian(w) - J_right) < tolerance);
    CHECK(max_abs(so3::left_jacobian_inverse(w) - J_left_inverse) < tolerance);
    CHECK(max_abs(so3::right_jacobian_inverse(w) - J_right_inverse) < tolerance);
    CHECK(max_abs(so3::left_jacobian(w) * so3::left_jacobian_inverse(w) - Eigen::Matrix3d::Identity()) < 1e-13);
    CHECK(max_abs(so3::right_jacobian(w) - so3::left_jacobian(w).transpose()) < 1e-15);
  }
}

// The textbook closed forms, without series, in long double. Their
// coefficients lose precision as the angle t shrinks ((1 - cos t)/t^2
// multiplies hat(w), of size t, and carries an error of eps/t^2), so they
// are evaluated with more digits: the reference's error is about
// epsilon(long double)/t, below 1e-14 for the angles used here with x87's
// 64-bit mantissa; where long double is double the bound below grows with it.
using Matrix3l = Eigen::Matrix<long double, 3, 3>;

Matrix3l hat_long(const Eigen::Vector3d& w) { return so3::hat(w).cast<long double>(); }

long double norm_long(const Eigen::Vector3d& w) { return std::sqrt(w.cast<long double>().squaredNorm()); }

Eigen::Matrix3d textbook_left_jacobian(const Eigen::Vector3d& w) {
  const long double t = norm_long(w);
  const Matrix3l W = hat_long(w);
  const Matrix3l J = Matrix3l::Identity() + (1 - std::cos(t)) / (t * t) * W + (t - std::sin(t)) / (t * t * t) * W * W;
  return J.cast<double>();
}

Eigen::Matrix3d textbook_left_jacobian_inverse(const Eigen::Vector3d& w) {
  const long double t = norm_long(w);
  const Matrix3l W = hat_long(w);
  const Matrix3l J =
      Matrix3l::Identity() - 0.5L * W + (1 / (t * t) - (1 + std::cos(t)) / (2 * t * std::sin(t))) * W * W;
  return J.cast<double>();
}

TEST_CASE("on both sides of the small-angle threshold the series are the closed forms") {
  // At the threshold hat(w)^2 weighs small_angle^2 = 1e-10, so a wrong
  // leading constant of a series (1/2, 1/6, 1/12) shows at ~1e-11, far above
  // the 1e-15 both sides agree to; the series' next terms weigh less than
  // rounding there, which is why they stop at t^2.
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double t : {0.999 * so3::small_angle, 1.001 * so3::small_angle, 1e-4, 1e-3, 0.7, 2.5}) {
    const Eigen::Vector3d w = t * n;
    INFO("angle " << t);
    const double reference_error = 8 * std::numeric_limits<long double>::epsilon() / t;
    CHECK(max_abs(so3::exp(w) - angle_axis(w)) < 1e-15);
    CHECK(max_abs(so3::left_jacobian(w) - textbook_left_jacobian(w)) < 1e-15 + reference_error);
    CHECK(max_abs(so3::left_jacobian_inverse(w) - textbook_left_jacobian_inverse(w)) < 1e-15 + reference_error);
  }
  CHECK(max_abs(so3::left_jacobian(Eigen::Vector3d::Zero()) - Eigen::Matrix3d::Identity()) == 0.0);
  CHECK(max_abs(so3::left_jacobian_inverse(Eigen::Vector3d::Zero()) - Eigen::Matrix3d::Identity()) == 0.0);
}
