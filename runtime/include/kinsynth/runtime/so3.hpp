// Rotations as rotation vectors (axis times angle): exp, log and their
// Jacobians. The one SO(3) of the tool and the runtime; generated code
// computes the same log through kinsynth/generated_support.hpp, which this
// header calls, so both give the same bits.
//
// Conventions (Sophus and manif use the same): hat(w) v = w x v, and for a
// small dw
//   exp(w + dw) = exp(J_l(w) dw) exp(w) = exp(w) exp(J_r(w) dw),
// so J_l is the Jacobian of exp in the base frame (dR R^T = hat(dω)), J_r in
// the body frame, and their inverses are the Jacobians of log.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "kinsynth/generated_support.hpp"

namespace kinsynth::runtime::so3 {

// Below this angle the coefficients of exp and the Jacobians are evaluated
// by their Taylor series: the closed forms divide by powers of the angle,
// and at this size the first dropped term is below 1e-20 relative.
inline constexpr double small_angle = 1e-5;

inline Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m(0, 0) = 0.0;
  m(0, 1) = -w[2];
  m(0, 2) = w[1];
  m(1, 0) = w[2];
  m(1, 1) = 0.0;
  m(1, 2) = -w[0];
  m(2, 0) = -w[1];
  m(2, 1) = w[0];
  m(2, 2) = 0.0;
  return m;
}

namespace detail {

// The coefficients of exp and J_l as functions of the angle t = |w|:
// a = sin(t)/t, b = (1 - cos(t))/t^2 (as 2 sin^2(t/2)/t^2, which does not
// cancel for small t) and c = (t - sin(t))/t^3.
struct Coefficients {
  double a;
  double b;
  double c;
};

inline Coefficients coefficients(double t2) {
  if (t2 < small_angle * small_angle) return {1.0 - t2 / 6.0, 0.5 - t2 / 24.0, 1.0 / 6.0 - t2 / 120.0};
  const double t = std::sqrt(t2);
  const double s = std::sin(0.5 * t) / (0.5 * t);
  const double sin_t = std::sin(t);
  return {sin_t / t, 0.5 * s * s, (t - sin_t) / (t2 * t)};
}

// I + a hat(w) + b hat(w)^2, entry by entry (hat(w)^2 = w w^T - |w|^2 I,
// its diagonal summed from the two other squares as the product would).
// Written out rather than as Eigen products: these functions are not
// templates, so every user of the runtime would compile the 3 x 3 product
// machinery three times over (7 % of what the compiler executes for a
// TU that runs identify_parameters, GCC 12 -O2).
inline Eigen::Matrix3d identity_plus(double a, double b, const Eigen::Vector3d& w) {
  const double x = w[0], y = w[1], z = w[2];
  Eigen::Matrix3d m;
  m(0, 0) = 1.0 - b * (y * y + z * z);
  m(1, 1) = 1.0 - b * (x * x + z * z);
  m(2, 2) = 1.0 - b * (x * x + y * y);
  m(0, 1) = b * x * y - a * z;
  m(1, 0) = b * x * y + a * z;
  m(0, 2) = b * x * z + a * y;
  m(2, 0) = b * x * z - a * y;
  m(1, 2) = b * y * z - a * x;
  m(2, 1) = b * y * z + a * x;
  return m;
}

inline double squared_norm(const Eigen::Vector3d& w) { return w[0] * w[0] + w[1] * w[1] + w[2] * w[2]; }

}  // namespace detail

// Rodrigues: exp(hat(w)) = I + a hat(w) + b hat(w)^2.
inline Eigen::Matrix3d exp(const Eigen::Vector3d& w) {
  const detail::Coefficients k = detail::coefficients(detail::squared_norm(w));
  return detail::identity_plus(k.a, k.b, w);
}

// The rotation vector with angle in [0, pi]: generated code's algorithm
// (the antisymmetric part up to 120 degrees, the symmetric part beyond,
// where the antisymmetric part vanishes). At exactly pi both w and -w are
// logs of R; the one returned has a positive component along the axis of
// R's largest diagonal entry.
inline Eigen::Vector3d log(const Eigen::Matrix3d& R) {
  double row_major[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) row_major[3 * i + j] = R(i, j);
  Eigen::Vector3d w;
  support::rotation_vector(row_major, w.data());
  return w;
}

// J_l(w) = I + b hat(w) + c hat(w)^2.
inline Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& w) {
  const detail::Coefficients k = detail::coefficients(detail::squared_norm(w));
  return detail::identity_plus(k.b, k.c, w);
}

// J_l(w)^-1 = I - hat(w)/2 + e hat(w)^2, e = (1 - (t/2) cot(t/2))/t^2;
// defined for t < 2 pi, which every log (t <= pi) satisfies.
inline Eigen::Matrix3d left_jacobian_inverse(const Eigen::Vector3d& w) {
  const double t2 = detail::squared_norm(w);
  const double t = std::sqrt(t2);
  double e;
  if (t < small_angle) {
    e = 1.0 / 12.0 + t2 / 720.0;
  } else {
    const double h = 0.5 * t;
    e = (1.0 - h * std::cos(h) / std::sin(h)) / t2;
  }
  return detail::identity_plus(-0.5, e, w);
}

// The angles (a, b, c) with Rx(a) Ry(b) Rz(c) = R, b in [-pi/2, pi/2]: the
// rotation of a block [Tx Ty Tz Rx Ry Rz]. Exact to rounding for any
// rotation, also at and near b = +-pi/2, where only a + c or a - c is
// determined: c then comes from row 0 (its error times cos b is all that R
// sees), and a from R Rz(-c) = Rx(a) Ry(b), whose column 1 is (0, cos a,
// sin a) with entries of unit size. At exact gimbal lock (cos b within a
// few ulps of 0) c is 0.
inline Eigen::Vector3d xyz_angles(const Eigen::Matrix3d& R) {
  // R(0,2) = sin b, R(0,1) = -cos b sin c, R(0,0) = cos b cos c.
  const double sin_b = std::clamp(R(0, 2), -1.0, 1.0);
  const double cos_b = std::hypot(R(0, 0), R(0, 1));
  const double b = std::atan2(sin_b, cos_b);
  const double c = cos_b > 4 * std::numeric_limits<double>::epsilon() ? std::atan2(-R(0, 1), R(0, 0)) : 0.0;
  // Column 1 of R Rz(-c): R (sin c, cos c, 0)^T.
  const double sin_c = std::sin(c), cos_c = std::cos(c);
  const double column1_y = R(1, 0) * sin_c + R(1, 1) * cos_c;
  const double column1_z = R(2, 0) * sin_c + R(2, 1) * cos_c;
  return Eigen::Vector3d(std::atan2(column1_z, column1_y), b, c);
}

// The body-frame Jacobians: J_r(w) = J_l(-w) = J_l(w)^T.
inline Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& w) { return left_jacobian(Eigen::Vector3d(-w[0], -w[1], -w[2])); }
inline Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& w) {
  return left_jacobian_inverse(Eigen::Vector3d(-w[0], -w[1], -w[2]));
}

}  // namespace kinsynth::runtime::so3
