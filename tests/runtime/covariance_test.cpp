// cov(dPi) = sigma^2 (J_a^T J_a)^-1 (paper eq. 28): checked against the
// same formula computed independently, and against the spread of estimates
// in repeated simulated experiments with the paper's noise level.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "kinsynth/runtime/runtime.hpp"
#include "planar2r_closed_form.hpp"
#include "redundant_planar2r.hpp"
#include "synthetic_measurements.hpp"

namespace kinsynth {
namespace {

using K = testing::Planar2rPosition;

TEST_CASE("the covariance equals sigma^2 (J_a^T J_a)^-1 of the stacked Jacobian") {
  std::mt19937 rng(71);
  // 19 measurements: two full batches of the workspace and a partial one.
  const auto q = testing::random_configurations<K>(19, 2.5, rng);
  const runtime::ParameterVector<K> p = testing::nominal<K>();
  // J_a stacked explicitly, inverted by LU: a second route to eq. 28.
  Eigen::MatrixXd J_a(3 * q.cols(), K::parameter_count);
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    Eigen::Matrix<double, 3, K::parameter_count, Eigen::RowMajor> J;
    K::measure(q.col(i).data(), p.data(), static_cast<double*>(nullptr), J.data());
    J_a.middleRows(3 * i, 3) = J;
  }
  const double sigma = 2e-4;
  const Eigen::MatrixXd expected = sigma * sigma * (J_a.transpose() * J_a).inverse();
  runtime::IdentificationWorkspace<K> ws;
  runtime::ParameterMatrix<K> cov;
  REQUIRE(runtime::parameter_covariance<K>(q, p, sigma, ws, cov));
  // Relative 1e-9: both invert a matrix of condition ~1e3 in double.
  CHECK((cov - expected).cwiseAbs().maxCoeff() < 1e-9 * expected.cwiseAbs().maxCoeff());
}

TEST_CASE("no covariance when parameters are not identifiable") {
  std::mt19937 rng(72);
  using R = testing::RedundantPlanar2r;
  const auto q = testing::random_configurations<R>(16, 2.5, rng);
  runtime::ParameterVector<R> p;
  p << 0, 0, 0, 0, 0.25, 0, 0.16;
  runtime::IdentificationWorkspace<R> ws;
  runtime::ParameterMatrix<R> cov;
  CHECK_FALSE(runtime::parameter_covariance<R>(q, p, 1e-4, ws, cov));
}

// The paper's simulation (section 7): the planar arm with base offsets, 16
// measurements with sigma = 0.2 mm per coordinate. Over 400 experiments:
// - the normalised error e^T C^-1 e is chi-square with 6 degrees of
//   freedom: mean 6, standard deviation of the mean sqrt(12 / 400) = 0.17,
//   so the mean must lie in 6 +- 0.9 (five standard deviations);
// - each parameter's error spread matches sqrt(C_ii): the sample standard
//   deviation has relative spread 1 / sqrt(2 * 400) = 3.5%, so the ratio
//   must lie in 1 +- 0.18;
// - residual_sigma estimates sigma: its mean within 5%.
TEST_CASE("with noise the estimate errors are distributed as the covariance predicts") {
  std::mt19937 rng(73);
  const double sigma = 0.2e-3;
  runtime::ParameterVector<K> truth = testing::nominal<K>();
  truth += (runtime::ParameterVector<K>() << 0.001, -0.002, 0.004, 0.003, -0.003, -0.001).finished();
  const auto q = testing::random_configurations<K>(16, 2.5, rng);
  runtime::IdentificationWorkspace<K> ws;
  runtime::ParameterMatrix<K> cov;
  REQUIRE(runtime::parameter_covariance<K>(q, truth, sigma, ws, cov));
  const runtime::ParameterMatrix<K> information = cov.inverse();

  constexpr int experiments = 400;
  double chi_square_sum = 0, sigma_sum = 0;
  runtime::ParameterVector<K> squared_error_sum = runtime::ParameterVector<K>::Zero();
  for (int e = 0; e < experiments; ++e) {
    const auto g = testing::simulate<K>(q, truth, sigma, rng);
    auto estimate = testing::nominal<K>();
    const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
    REQUIRE_MESSAGE(summary.converged(), summary.message());
    const runtime::ParameterVector<K> error = estimate - truth;
    chi_square_sum += error.dot(information * error);
    squared_error_sum += error.cwiseAbs2();
    sigma_sum += summary.residual_sigma;
  }
  const double mean_chi_square = chi_square_sum / experiments;
  CHECK(std::abs(mean_chi_square - 6.0) < 0.9);
  for (int i = 0; i < K::parameter_count; ++i) {
    const double spread_ratio = std::sqrt(squared_error_sum[i] / experiments / cov(i, i));
    INFO("parameter " << i << ": spread / predicted = " << spread_ratio);
    CHECK(std::abs(spread_ratio - 1.0) < 0.18);
  }
  CHECK(std::abs(sigma_sum / experiments - sigma) < 0.05 * sigma);
}

}  // namespace
}  // namespace kinsynth
