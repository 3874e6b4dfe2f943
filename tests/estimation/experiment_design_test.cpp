// Experiment design for one axis (paper 6.1).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "error/error.hpp"
#include "estimation/experiment_design.hpp"

using namespace kinsynth;

namespace {
constexpr double pi = std::numbers::pi;

double sum_cos(const std::vector<double>& q) {
  double s = 0;
  for (double v : q) s += std::cos(v);
  return s;
}
double sum_sin(const std::vector<double>& q) {
  double s = 0;
  for (double v : q) s += std::sin(v);
  return s;
}
}  // namespace

TEST_CASE("revolute D-optimal readings are unit vectors summing to zero (eq. 26')") {
  for (int m = 2; m <= 20; ++m) {
    const auto q = optimal_axis_readings(JointType::Revolute, m, -pi, pi);
    CHECK(std::abs(sum_cos(q)) < 1e-12);
    CHECK(std::abs(sum_sin(q)) < 1e-12);
    for (double v : q) {
      CHECK(v >= -pi - 1e-12);
      CHECK(v <= pi + 1e-12);
    }
  }
  const auto two = optimal_axis_readings(JointType::Revolute, 2, -pi, pi);
  CHECK(std::abs(two[1] - two[0]) == doctest::Approx(pi));
  const auto three = optimal_axis_readings(JointType::Revolute, 3, -pi, pi);
  CHECK(three[1] - three[0] == doctest::Approx(2 * pi / 3));
}

TEST_CASE("prismatic D-optimal readings sit at the two ends of the stroke") {
  const auto q = optimal_axis_readings(JointType::Prismatic, 6, 0.1, 0.5);
  int low = 0, high = 0;
  for (double v : q) {
    low += v == 0.1;
    high += v == 0.5;
  }
  CHECK(low == 3);
  CHECK(high == 3);
}

TEST_CASE("the proposed prismatic plan lowers the axis error 1.4-1.6x against a uniform one") {
  // Closed form: for m readings over a stroke of half-length r, the uniform
  // plan has sum of squared deviations r^2 m (m+1) / (3 (m-1)); the two-ends
  // plan r^2 m, or r^2 (m^2 - 1) / m for odd m (the paper's replacement of m
  // in eq. 27). So the eps ratio is sqrt(3 (m-1) / (m+1)) for even m and
  // sqrt(3) (m-1) / m for odd m: 1.39 at m = 5 up to 1.65 at m = 20, the
  // paper's "1.4-1.6x" read off its Fig. 1.
  for (int m = 5; m <= 20; ++m) {
    const double uniform = axis_orientation_error(JointType::Prismatic, uniform_axis_readings(JointType::Prismatic, m, 0.0, 0.4), 0, 1e-4);
    const double optimal =
        axis_orientation_error(JointType::Prismatic, optimal_axis_readings(JointType::Prismatic, m, 0.0, 0.4), 0, 1e-4);
    const double ratio = uniform / optimal;
    CAPTURE(m);
    const double expected = m % 2 == 0 ? std::sqrt(3.0 * (m - 1) / (m + 1)) : std::sqrt(3.0) * (m - 1) / m;
    CHECK(ratio == doctest::Approx(expected).epsilon(1e-10));
    CHECK(ratio > 1.38);
    CHECK(ratio < 1.66);
  }
}

TEST_CASE("the revolute axis error of the proposed plan is sigma sqrt(5 / (r^2 m))") {
  // With the centred circle points of eq. (26'), sum skew^T skew =
  // r^2 m diag(1/2, 1/2, 1), whose inverse has trace 5 / (r^2 m).
  for (int m : {3, 5, 8, 13}) {
    const double eps = axis_orientation_error(JointType::Revolute, optimal_axis_readings(JointType::Revolute, m, -pi, pi), 0.4, 2e-4);
    CHECK(eps == doctest::Approx(2e-4 * std::sqrt(5.0 / (0.16 * m))).epsilon(1e-10));
    const double uniform = axis_orientation_error(JointType::Revolute, uniform_axis_readings(JointType::Revolute, m, -pi / 2, pi / 2), 0.4, 2e-4);
    CHECK(uniform > eps);
  }
}

TEST_CASE("in a limited range the optimised readings stay in range and beat the uniform spread") {
  const double lo = -100 * pi / 180, hi = 100 * pi / 180;
  for (int m : {4, 5, 9}) {
    const auto q = optimal_axis_readings(JointType::Revolute, m, lo, hi);
    for (double v : q) {
      CHECK(v >= lo - 1e-12);
      CHECK(v <= hi + 1e-12);
    }
    CHECK(axis_orientation_error(JointType::Revolute, q, 0.3, 1e-4) <
          axis_orientation_error(JointType::Revolute, uniform_axis_readings(JointType::Revolute, m, lo, hi), 0.3, 1e-4));
  }
}

TEST_CASE("product plans enumerate every combination") {
  const Eigen::MatrixXd plan = product_plan({{1, 2}, {10, 20, 30}});
  REQUIRE(plan.rows() == 2);
  REQUIRE(plan.cols() == 6);
  CHECK(plan(0, 0) == 1);
  CHECK(plan(1, 0) == 10);
  CHECK(plan(1, 2) == 30);
  CHECK(plan(0, 5) == 2);
  CHECK(plan(1, 5) == 30);
}

TEST_CASE("bad plan requests are refused") {
  CHECK_THROWS_AS(optimal_axis_readings(JointType::Revolute, 1, -1, 1), kinsynth::InputError);
  CHECK_THROWS_AS(uniform_axis_readings(JointType::Revolute, 5, 1, 1), kinsynth::InputError);
}

TEST_CASE("over a full turn or more the uniform readings are distinct angles") {
  // -180 deg and 180 deg are one angle: a uniform plan over [-pi, pi] with
  // both ends included measures one direction twice, and with m = 3 only two
  // directions, which leaves the axis error unbounded.
  for (const double half : {pi, 2 * pi}) {
    for (int m : {3, 4, 5, 8}) {
      CAPTURE(m);
      CAPTURE(half);
      const auto q = uniform_axis_readings(JointType::Revolute, m, -half, half);
      for (std::size_t i = 0; i < q.size(); ++i) {
        CHECK(q[i] >= -half);
        CHECK(q[i] <= half);
        for (std::size_t k = 0; k < i; ++k) {
          const double apart = std::remainder(q[i] - q[k], 2 * pi);
          CHECK(std::abs(apart) > 2 * pi / m - 1e-9);
        }
      }
      // Equally spaced over the turn, the uniform set meets eq. (26') as well:
      // the two plans are equally good, and both errors are the closed form.
      const double uniform = axis_orientation_error(JointType::Revolute, q, 0.4, 2e-4);
      const double optimal =
          axis_orientation_error(JointType::Revolute, optimal_axis_readings(JointType::Revolute, m, -half, half), 0.4, 2e-4);
      CHECK(uniform == doctest::Approx(2e-4 * std::sqrt(5.0 / (0.16 * m))).epsilon(1e-10));
      CHECK(optimal == doctest::Approx(uniform).epsilon(1e-10));
    }
  }
  // A prismatic stroke keeps both ends.
  const auto line = uniform_axis_readings(JointType::Prismatic, 3, -pi, pi);
  CHECK(line.front() == -pi);
  CHECK(line.back() == pi);
}

TEST_CASE("a product plan larger than its limit is refused before it is built") {
  // 1000 readings on each of 7 joints is 1e21 configurations: more than an
  // Eigen::Index holds, so a plain product overflows.
  const std::vector<std::size_t> sizes(7, 1000);
  CHECK_FALSE(product_plan_size(sizes, std::numeric_limits<Eigen::Index>::max()).has_value());
  CHECK(product_plan_size({2, 3, 4}, 24) == std::optional<Eigen::Index>(24));
  CHECK_FALSE(product_plan_size({2, 3, 4}, 23).has_value());
  CHECK(product_plan_size({}, 10) == std::optional<Eigen::Index>(1));
  const std::vector<std::vector<double>> big(7, std::vector<double>(1000, 0.0));
  CHECK_THROWS_WITH_AS(product_plan(big), doctest::Contains("more than 1000000 configurations"), kinsynth::InputError);
  CHECK(product_plan({{1, 2}, {3, 4}}, 4).cols() == 4);
  CHECK_THROWS_AS(product_plan({{1, 2}, {3, 4}}, 3), kinsynth::InputError);
}
