#include "puma560_closed_form.hpp"

#include <cmath>
#include <numbers>

namespace kinsynth::testing {
namespace {

// The textbook standard DH link matrix Rz(theta) Tz(d) Tx(a) Rx(alpha),
// written out element by element.
Eigen::Matrix4d dh_link(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return A;
}

}  // namespace

Puma560Pose puma560_closed_form(const std::array<double, 6>& q, double tool_z) {
  constexpr double half_pi = std::numbers::pi / 2;
  // a, alpha, d of examples/robots/puma560.kin (Corke's PUMA-560 table).
  const std::array<double, 6> a{0, 0.4318, 0.0203, 0, 0, 0};
  const std::array<double, 6> alpha{half_pi, 0, -half_pi, half_pi, -half_pi, 0};
  const std::array<double, 6> d{0, 0, 0.15005, 0.4318, 0, 0};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < 6; ++i) T = T * dh_link(q[i], d[i], a[i], alpha[i]);
  const Eigen::Vector4d tool = T * Eigen::Vector4d(0, 0, tool_z, 1);
  return {tool.head<3>(), T.topLeftCorner<3, 3>()};
}

}  // namespace kinsynth::testing
