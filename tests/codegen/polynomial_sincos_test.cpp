// The batch entry points' polynomial sine and cosine against std::sin and
// std::cos, over and beyond the joint ranges of the reference robots.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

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

// The lanes of `angles` (a multiple of 8 of them) through support::sincos_lanes,
// 8 at a time, in vectors V of T (by default the batch functions' native ones).
template <class T, class V = typename kinsynth::support::Lanes<T>::type>
void sincos_in_lanes(const std::vector<T>& angles, std::vector<T>& s, std::vector<T>& c) {
  constexpr int lanes = sizeof(V) / sizeof(T), vectors = 8 / lanes;
  s.resize(angles.size());
  c.resize(angles.size());
  for (std::size_t i = 0; i < angles.size(); i += 8) {
    V x[vectors], sines[vectors], cosines[vectors];
    for (int v = 0; v < vectors; ++v) kinsynth::support::gather(x[v], angles.data() + i + v * lanes, 1, lanes);
    kinsynth::support::sincos_lanes(x, sines, cosines);
    for (int k = 0; k < 8; ++k) {
      s[i + k] = kinsynth::support::lane(sines[k / lanes], k % lanes);
      c[i + k] = kinsynth::support::lane(cosines[k / lanes], k % lanes);
    }
  }
}

// The single-pose and batch loops (sincos_all, sincos_lanes) take doubles
// (and the batch floats) by native vectors with GCC and Clang, another
// reduction of the same polynomials: the same values bit for bit as the
// scalar sincos, signs of zero included, at random angles, at the quadrant
// boundaries and at +-pi.
TEST_CASE("the vector loops give the scalar polynomial's values bit for bit") {
  const double pi = 3.14159265358979323846;
  std::vector<double> angles = {0.0, -0.0, pi, -pi, pi / 2, -pi / 2, 1e-300, -1e-300, 1e5, -1e5};
  for (int k = -16; k <= 16; ++k)
    for (double offset : {-1e-12, 0.0, 1e-12}) angles.push_back(k * pi / 4 + offset);
  std::mt19937 rng(11);
  for (double range : {1e-6, 1.0, 4.0, 100.0, 1e5}) {
    std::uniform_real_distribution<double> uniform(-range, range);
    for (int i = 0; i < 20000; ++i) angles.push_back(uniform(rng));
  }
  while (angles.size() % 8 != 0) angles.push_back(0.5);
  const auto same = [](auto a, auto b) { return a == b && std::signbit(a) == std::signbit(b); };
  std::vector<double> s8, c8;
  sincos_in_lanes(angles, s8, c8);
  int differing = 0;
  for (std::size_t i = 0; i < angles.size(); i += 8) {
    // Six angles, as a PUMA-560 pose (padded inside).
    double x6[6], s6[6], c6[6];
    std::copy(angles.begin() + static_cast<std::ptrdiff_t>(i), angles.begin() + static_cast<std::ptrdiff_t>(i) + 6, x6);
    kinsynth::support::sincos_all(x6, s6, c6);
    for (std::size_t j = 0; j < 8; ++j) {
      double s = 0, c = 0;
      sincos(angles[i + j], s, c);
      if (!same(s8[i + j], s) || !same(c8[i + j], c)) ++differing;
      if (j < 6 && (!same(s6[j], s) || !same(c6[j], c))) ++differing;
    }
  }
  CHECK(differing == 0);
#if defined(KINSYNTH_SUPPORT_WIDE_DISPATCH)
  // The batch functions' four-lane path (AVX2 in a build for SSE2), where
  // this processor runs it.
  if (kinsynth::support::wide_lanes_available()) {
    std::vector<double> s_wide, c_wide;
    sincos_in_lanes<double, kinsynth::support::wide_double>(angles, s_wide, c_wide);
    int wide_differing = 0;
    for (std::size_t i = 0; i < angles.size(); ++i)
      if (!same(s_wide[i], s8[i]) || !same(c_wide[i], c8[i])) ++wide_differing;
    CHECK(wide_differing == 0);
  }
#endif

  std::vector<float> float_angles(angles.begin(), angles.end()), s_float, c_float;
  sincos_in_lanes(float_angles, s_float, c_float);
  int float_differing = 0;
  for (std::size_t i = 0; i < float_angles.size(); ++i) {
    float s = 0, c = 0;
    kinsynth::support::sincos(float_angles[i], s, c);
    if (!same(s_float[i], s) || !same(c_float[i], c)) ++float_differing;
  }
  CHECK(float_differing == 0);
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
