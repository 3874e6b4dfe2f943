// The seeded draws are fixed by the seed alone: pinned against the output
// the C++ standard specifies for std::mt19937_64 (its 10000th output from
// the default seed 5489 is 9981545732273789042, [rand.predef]) through the
// documented formulas, and checked for the distributions they claim.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "analysis/seeded_random.hpp"

namespace kinsynth {
namespace {

constexpr std::uint64_t output_10000 = 9981545732273789042ULL;

std::mt19937_64 engine_before_output_10000() {
  std::mt19937_64 engine;  // default seed 5489
  engine.discard(9999);
  return engine;
}

TEST_CASE("the engine is the standard's: its 10000th output from the default seed") {
  std::mt19937_64 engine = engine_before_output_10000();
  CHECK(engine() == output_10000);
}

TEST_CASE("a uniform draw is the top 53 bits of one output times 2^-53") {
  // 9981545732273789042 >> 11 = 4873801627086811; times 2^-53 (exact in
  // double) = 0x1.150b25eb02fdbp-1 = 0.5411006783847329.
  std::mt19937_64 engine = engine_before_output_10000();
  CHECK(draw_unit_uniform(engine) == 0x1.150b25eb02fdbp-1);
  engine = engine_before_output_10000();
  // -2.5 + 0.5411006783847329 * 4 = -0.33559728646106857 (one rounding).
  CHECK(draw_uniform(engine, -2.5, 1.5) == doctest::Approx(-0.33559728646106857).epsilon(1e-15));
}

TEST_CASE("a normal draw is Marsaglia's polar method on two uniform draws") {
  // The pair from outputs 10000 and 10001; the formula applied by hand.
  std::mt19937_64 reference = engine_before_output_10000();
  const double u = 2.0 * static_cast<double>(reference() >> 11) * 0x1.0p-53 - 1.0;
  const double v = 2.0 * static_cast<double>(reference() >> 11) * 0x1.0p-53 - 1.0;
  const double s = u * u + v * v;
  REQUIRE(s < 1.0);  // accepted at the first try, so two outputs make it
  CHECK(u == 0.08220135676946572);  // 2 * 0.5411006783847329 - 1, exact
  std::mt19937_64 engine = engine_before_output_10000();
  CHECK(draw_normal(engine) == u * std::sqrt(-2.0 * std::log(s) / s));
  // The dropped partner leaves the engine after exactly those two outputs.
  CHECK(engine() == reference());
}

TEST_CASE("the draws have the distributions they claim") {
  std::mt19937_64 engine(42);
  constexpr int n = 200000;
  std::vector<double> normal(n);
  std::vector<double> uniform(n);
  for (int i = 0; i < n; ++i) normal[static_cast<std::size_t>(i)] = draw_normal(engine);
  for (int i = 0; i < n; ++i) uniform[static_cast<std::size_t>(i)] = draw_unit_uniform(engine);
  const auto mean = [](const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / x.size(); };
  const auto moment = [](const std::vector<double>& x, int p) {
    double sum = 0;
    for (double v : x) sum += std::pow(v, p);
    return sum / static_cast<double>(x.size());
  };
  // Five standard errors: sd(mean) = 1/sqrt(n) = 2.2e-3, sd of the second
  // moment sqrt(2/n) = 3.2e-3, of the fourth sqrt(96/n) = 2.2e-2; for the
  // uniform sd(mean) = sqrt(1/12/n) = 6.5e-4.
  CHECK(std::abs(mean(normal)) < 5 * 2.3e-3);
  CHECK(std::abs(moment(normal, 2) - 1.0) < 5 * 3.2e-3);
  CHECK(std::abs(moment(normal, 4) - 3.0) < 5 * 2.2e-2);
  CHECK(std::abs(mean(uniform) - 0.5) < 5 * 6.5e-4);
  CHECK(std::abs(moment(uniform, 2) - 1.0 / 3.0) < 5 * 6.7e-4);  // sd sqrt(4/45/n)
  for (double x : uniform) REQUIRE((x >= 0.0 && x < 1.0));
}

TEST_CASE("indices are uniform and a seeded shuffle is a permutation") {
  std::mt19937_64 engine(3);
  std::vector<int> counts(7, 0);
  constexpr int n = 70000;
  for (int i = 0; i < n; ++i) ++counts[draw_index(engine, 7)];
  // Each count is binomial(n, 1/7): sd sqrt(n (1/7)(6/7)) = 92.6.
  for (int c : counts) CHECK(std::abs(c - n / 7) < 5 * 92.6);
  CHECK(draw_index(engine, 1) == 0);

  std::vector<int> values(50);
  std::iota(values.begin(), values.end(), 0);
  std::vector<int> shuffled = values;
  shuffle_seeded(shuffled, engine);
  CHECK(shuffled != values);
  std::vector<int> sorted = shuffled;
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == values);
}

}  // namespace
}  // namespace kinsynth
