// The generated functions instantiate with an automatic-differentiation
// scalar (a small forward-mode dual number), and its derivatives of the
// generated pose equal the generated Jacobians.
#include <doctest/doctest.h>

#include <cmath>

#include "puma560_pose.hpp"
#include "scara_position.hpp"

namespace dual {

// value + derivative * epsilon, epsilon^2 = 0.
struct Dual {
  double value = 0;
  double derivative = 0;
  Dual() = default;
  explicit Dual(double v, double d = 0) : value(v), derivative(d) {}
};
inline Dual operator+(Dual a, Dual b) { return Dual(a.value + b.value, a.derivative + b.derivative); }
inline Dual operator-(Dual a, Dual b) { return Dual(a.value - b.value, a.derivative - b.derivative); }
inline Dual operator-(Dual a) { return Dual(-a.value, -a.derivative); }
inline Dual operator*(Dual a, Dual b) { return Dual(a.value * b.value, a.derivative * b.value + a.value * b.derivative); }
inline Dual operator/(Dual a, Dual b) {
  return Dual(a.value / b.value, (a.derivative * b.value - a.value * b.derivative) / (b.value * b.value));
}
inline bool operator<(Dual a, Dual b) { return a.value < b.value; }
inline bool operator>(Dual a, Dual b) { return a.value > b.value; }
inline Dual sin(Dual a) { return Dual(std::sin(a.value), std::cos(a.value) * a.derivative); }
inline Dual cos(Dual a) { return Dual(std::cos(a.value), -std::sin(a.value) * a.derivative); }
inline Dual sqrt(Dual a) {
  const double r = std::sqrt(a.value);
  return Dual(r, r > 0 ? a.derivative / (2 * r) : 0.0);
}
inline Dual atan2(Dual y, Dual x) {
  const double n = x.value * x.value + y.value * y.value;
  return Dual(std::atan2(y.value, x.value), (x.value * y.derivative - y.value * x.derivative) / n);
}

}  // namespace dual

namespace {

using dual::Dual;

// Exact derivatives on both sides, by different routes (differential
// transforms vs. the chain rule through every operation): only round-off
// separates them.
constexpr double tolerance = 1e-12;

template <class K>
void check_derivatives() {
  double q[K::dof], params[K::parameter_count];
  for (int j = 0; j < K::dof; ++j) q[j] = 0.3 * (j + 1) - 0.7;
  for (int i = 0; i < K::parameter_count; ++i)
    params[i] = K::model_parameters[static_cast<std::size_t>(i)] + 0.02 * ((i % 5) - 2);
  double J_q[6 * K::dof], J_params[K::measurement_size * K::parameter_count];
  K::joint_jacobian(q, params, J_q);
  K::measure(q, params, static_cast<double*>(nullptr), J_params);

  // Seeds one input at a time and compares the dual part of the position.
  const auto position_derivative = [&](bool joint, int index, Dual* position) {
    Dual dq[K::dof], dp[K::parameter_count > 0 ? K::parameter_count : 1];
    for (int j = 0; j < K::dof; ++j) dq[j] = Dual(q[j], joint && j == index ? 1.0 : 0.0);
    for (int i = 0; i < K::parameter_count; ++i) dp[i] = Dual(params[i], !joint && i == index ? 1.0 : 0.0);
    Dual rotation[9];
    K::forward_kinematics(dq, dp, rotation, position);
  };
  for (int j = 0; j < K::dof; ++j) {
    Dual position[3];
    position_derivative(true, j, position);
    for (int r = 0; r < 3; ++r) CHECK(std::abs(position[r].derivative - J_q[r * K::dof + j]) < tolerance);
  }
  for (int i = 0; i < K::parameter_count; ++i) {
    Dual position[3];
    position_derivative(false, i, position);
    for (int r = 0; r < 3; ++r)
      CHECK(std::abs(position[r].derivative - J_params[r * K::parameter_count + i]) < tolerance);
  }
  // measure and joint_jacobian instantiate with the dual type as well, and
  // their values match the double ones: to rounding, since the dual type
  // takes the joints' sines and cosines from the library and double from
  // the polynomial support::sincos (within 2 ulp of it; see
  // support::sincos_all), a difference of a few units in the last place.
  const auto same_value = [](double dual_value, double value) {
    return std::abs(dual_value - value) <= 1e-15 * (1.0 + std::abs(value));
  };
  Dual dq[K::dof], dp[K::parameter_count];
  for (int j = 0; j < K::dof; ++j) dq[j] = Dual(q[j]);
  for (int i = 0; i < K::parameter_count; ++i) dp[i] = Dual(params[i]);
  Dual g[K::measurement_size], J[K::measurement_size * K::parameter_count], Jq[6 * K::dof];
  K::measure(dq, dp, g, J);
  K::joint_jacobian(dq, dp, Jq);
  for (int k = 0; k < K::measurement_size * K::parameter_count; ++k) CHECK(same_value(J[k].value, J_params[k]));
  for (int k = 0; k < 6 * K::dof; ++k) CHECK(same_value(Jq[k].value, J_q[k]));
  // Prepared dual parameters carry the same derivatives.
  const typename K::template Prepared<Dual> prepared = K::prepare(dp);
  Dual J_prepared[K::measurement_size * K::parameter_count];
  K::measure(dq, prepared, static_cast<Dual*>(nullptr), J_prepared);
  for (int k = 0; k < K::measurement_size * K::parameter_count; ++k) CHECK(J_prepared[k].value == J[k].value);
}

TEST_CASE("dual-number derivatives of the generated pose equal the generated Jacobians") {
  check_derivatives<kinsynth::generated::puma560_pose::Kinematics>();
  check_derivatives<kinsynth::generated::scara_position::Kinematics>();
}

}  // namespace
