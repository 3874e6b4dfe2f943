// The batch entry points' polynomial sine and cosine against std::sin and
// std::cos, over and beyond the joint ranges of the reference robots.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "kinsynth/generated_support.hpp"

namespace {

using kinsynth::support::sincos;

// 2 units in the last place of a value of magnitude 1 (2^-52 = 2.2e-16):
// the accuracy the header states for |x| < 1e5.
constexpr double two_ulp_of_one = 4.5e-16;

TEST_CASE("polynomial sincos is within 2 ulp of std::sin and std::cos") {
  std::mt19937 rng(7);
  for (double range : {1.0, 10.0, 100.0, 1e5}) {
    CAPTURE(range);
    double worst = 0;
    std::uniform_real_distribution<double> uniform(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = uniform(rng);
      double s = 0, c = 0;
      sincos(x, s, c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
    CHECK(worst < two_ulp_of_one);
  }
}

TEST_CASE("polynomial sincos at the quadrant boundaries and exact values") {
  const double pi = 3.14159265358979323846;
  for (int k = -8; k <= 8; ++k) {
    for (double offset : {-1e-9, 0.0, 1e-9}) {
      const double x = k * pi / 4 + offset;
      double s = 0, c = 0;
      sincos(x, s, c);
      CHECK(std::abs(s - std::sin(x)) < two_ulp_of_one);
      CHECK(std::abs(c - std::cos(x)) < two_ulp_of_one);
    }
  }
  double s = 1, c = 0;
  sincos(0.0, s, c);
  CHECK(s == 0.0);
  CHECK(c == 1.0);
}

// The generated headers' prepared_model_parameters evaluates it at compile time.
TEST_CASE("polynomial sincos is a constant expression with the run-time result") {
  constexpr std::pair<double, double> at_compile_time = [] {
    double s = 0, c = 0;
    sincos(2.5, s, c);
    return std::pair{s, c};
  }();
  double s = 0, c = 0;
  volatile double x = 2.5;
  sincos(x, s, c);
  CHECK(at_compile_time.first == s);
  CHECK(at_compile_time.second == c);
}

}  // namespace
