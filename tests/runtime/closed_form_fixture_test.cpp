// The hand-written planar models must be right before they can test
// anything: their Jacobians against central differences of their own
// measurements (h = 1e-6 on values below 0.5 m: truncation ~1e-13,
// rounding ~1e-10; tolerance 1e-8).
#include <doctest/doctest.h>

#include <random>

#include "planar2r_closed_form.hpp"
#include "redundant_planar2r.hpp"

namespace kinsynth {
namespace {

template <class K>
void check_jacobian(const double* q, const double* p) {
  constexpr int n = K::parameter_count, m = K::measurement_size;
  double J[m * n];
  K::measure(q, p, static_cast<double*>(nullptr), J);
  constexpr double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    double plus[n], minus[n], g_plus[m], g_minus[m];
    for (int i = 0; i < n; ++i) plus[i] = minus[i] = p[i];
    plus[k] += h;
    minus[k] -= h;
    K::measure(q, plus, g_plus, static_cast<double*>(nullptr));
    K::measure(q, minus, g_minus, static_cast<double*>(nullptr));
    for (int r = 0; r < m; ++r) {
      INFO("row " << r << " parameter " << k);
      CHECK(std::abs((g_plus[r] - g_minus[r]) / (2 * h) - J[r * n + k]) < 1e-8);
    }
  }
}

TEST_CASE("the hand-written planar models' Jacobians match central differences") {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), error(-0.01, 0.01);
  for (int trial = 0; trial < 50; ++trial) {
    const double q[2] = {angle(rng), angle(rng)};
    double p[6];
    for (int i = 0; i < 6; ++i) p[i] = testing::planar2r_nominal[static_cast<std::size_t>(i)] + error(rng);
    check_jacobian<testing::Planar2rPosition>(q, p);
    // keep t12 away from the +-pi wrap of the rotation vector
    if (std::abs(std::remainder(q[0] + q[1] + p[2] + p[4], 2 * std::acos(-1.0))) < 3.0)
      check_jacobian<testing::Planar2rPose>(q, p);
    const double p7[7] = {p[0], p[1], error(rng), p[2], p[3], p[4], p[5]};
    check_jacobian<testing::RedundantPlanar2r>(q, p7);
  }
}

}  // namespace
}  // namespace kinsynth
