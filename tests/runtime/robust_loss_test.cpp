// Robust losses: rho and its weight rho' at values worked out by hand, the
// weight as the derivative of rho (central differences), and the normal
// equations of the one solver as the gradient of the robust cost.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "kinsynth/runtime/runtime.hpp"
#include "kinsynth/runtime/robust_loss.hpp"
#include "planar2r_closed_form.hpp"
#include "synthetic_measurements.hpp"

namespace kinsynth {
namespace {

using runtime::LossKind;
using runtime::RobustLoss;

constexpr LossKind robust_kinds[] = {LossKind::Huber, LossKind::Cauchy, LossKind::SoftL1};

TEST_CASE("each loss's rho and weight at values worked out by hand") {
  // Huber, a = 2: quadratic up to s = 4; at s = 9 (|r| = 3) 2 a |r| - a^2 = 8, weight a / |r| = 2/3.
  CHECK(RobustLoss{LossKind::Huber, 2.0}(3.0).rho == doctest::Approx(3.0));
  CHECK(RobustLoss{LossKind::Huber, 2.0}(3.0).weight == 1.0);
  CHECK(RobustLoss{LossKind::Huber, 2.0}(9.0).rho == doctest::Approx(8.0));
  CHECK(RobustLoss{LossKind::Huber, 2.0}(9.0).weight == doctest::Approx(2.0 / 3.0));
  // Cauchy, a = 1: at s = e - 1, log(e) = 1; weight 1 / e.
  CHECK(RobustLoss{LossKind::Cauchy, 1.0}(std::exp(1.0) - 1.0).rho == doctest::Approx(1.0));
  CHECK(RobustLoss{LossKind::Cauchy, 1.0}(std::exp(1.0) - 1.0).weight == doctest::Approx(std::exp(-1.0)));
  // Cauchy, a = 3: at s = 9, 9 log 2; weight 1/2.
  CHECK(RobustLoss{LossKind::Cauchy, 3.0}(9.0).rho == doctest::Approx(9.0 * std::log(2.0)));
  CHECK(RobustLoss{LossKind::Cauchy, 3.0}(9.0).weight == doctest::Approx(0.5));
  // soft-l1, a = 1: at s = 3, 2 (2 - 1) = 2; weight 1/2. a = 0.5, s = 2: 2/4 (3 - 1) = 1, weight 1/3.
  CHECK(RobustLoss{LossKind::SoftL1, 1.0}(3.0).rho == doctest::Approx(2.0));
  CHECK(RobustLoss{LossKind::SoftL1, 1.0}(3.0).weight == doctest::Approx(0.5));
  CHECK(RobustLoss{LossKind::SoftL1, 0.5}(2.0).rho == doctest::Approx(1.0));
  CHECK(RobustLoss{LossKind::SoftL1, 0.5}(2.0).weight == doctest::Approx(1.0 / 3.0));
  // The squared loss is plain least squares.
  CHECK(RobustLoss{}(7.5).rho == 7.5);
  CHECK(RobustLoss{}(7.5).weight == 1.0);
}

TEST_CASE("every loss is s near zero, its weight is drho/ds, and it grows more slowly than s") {
  for (const LossKind kind : robust_kinds) {
    INFO(runtime::loss_name(kind));
    const RobustLoss loss{kind, 0.3};
    CHECK(loss(1e-12).rho == doctest::Approx(1e-12).epsilon(1e-6));
    CHECK(loss(0.0).weight == doctest::Approx(1.0));
    for (double s : {1e-4, 0.05, 0.3, 2.0, 50.0}) {
      const double h = 1e-6 * s;
      const double derivative = (loss(s + h).rho - loss(s - h).rho) / (2 * h);
      CHECK(loss(s).weight == doctest::Approx(derivative).epsilon(1e-6));
      CHECK(loss(s).rho <= s * (1 + 1e-12));
      CHECK(loss(s).weight <= 1.0);
    }
  }
}

TEST_CASE("J^T W r is half the negative gradient of the robust cost (central differences)") {
  using K = testing::Planar2rPosition;
  std::mt19937 rng(11);
  const auto q = testing::random_configurations<K>(30, 2.5, rng);
  auto truth = testing::nominal<K>();
  truth[3] += 0.004;
  auto g = testing::simulate<K>(q, truth, 1e-4, rng);
  g(0, 7) += 0.01;  // an outlier well beyond the scale
  runtime::IdentificationWorkspace<K> ws;
  const runtime::ParameterVector<K> x = testing::nominal<K>();
  for (const LossKind kind : robust_kinds) {
    INFO(runtime::loss_name(kind));
    const RobustLoss loss{kind, 5e-4};
    runtime::ParameterMatrix<K> JtJ;
    runtime::ParameterVector<K> Jtr;
    runtime::evaluate_normal_equations<K>(q, g, x, loss, ws, &JtJ, &Jtr);
    for (int k = 0; k < K::parameter_count; ++k) {
      const double h = 1e-7;
      runtime::ParameterVector<K> plus = x, minus = x;
      plus[k] += h;
      minus[k] -= h;
      const double gradient = (runtime::evaluate_normal_equations<K>(q, g, plus, loss, ws, nullptr, nullptr) -
                               runtime::evaluate_normal_equations<K>(q, g, minus, loss, ws, nullptr, nullptr)) /
                              (2 * h);
      CHECK(Jtr[k] == doctest::Approx(-0.5 * gradient).epsilon(1e-5));
    }
  }
}

TEST_CASE("a robust fit on generated code discounts an outlier the plain fit is pulled by") {
  using K = testing::Planar2rPosition;
  std::mt19937 rng(4);
  const auto q = testing::random_configurations<K>(40, 2.5, rng);
  auto truth = testing::nominal<K>();
  for (int k = 0; k < K::parameter_count; ++k) truth[k] += 0.002 * (k % 2 ? 1 : -1);
  auto g = testing::simulate<K>(q, truth, 2e-5, rng);
  g(1, 3) += 0.005;
  runtime::IdentificationWorkspace<K> ws;
  auto plain = testing::nominal<K>();
  const auto s_plain = runtime::identify_parameters<K>(q, g, plain, ws);
  REQUIRE(s_plain.converged());
  for (const LossKind kind : robust_kinds) {
    INFO(runtime::loss_name(kind));
    runtime::IdentificationOptions options;
    options.loss = {kind, 1e-4};
    auto robust = plain;
    const auto s = runtime::identify_parameters<K>(q, g, robust, ws, options);
    INFO(s.message());
    CHECK(s.converged());
    // sigma of the plain fit is about 0.005 / sqrt(80), that of a fit
    // without the outlier 2e-5 / sqrt(2): the robust estimate must sit near the
    // truth, ten times nearer than the plain one.
    CHECK((robust - truth).norm() * 10 < (plain - truth).norm());
  }
}

}  // namespace
}  // namespace kinsynth
