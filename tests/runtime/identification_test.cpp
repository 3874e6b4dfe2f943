// Identification recovers the parameters that produced the measurements.
//
// Noise-free data: the true parameters are an exact zero of the cost, the
// model is identifiable (six independent columns over 20 random
// configurations), so both methods converge quadratically and must land
// within 1e-9 of the truth (the limit is rounding in the residuals,
// ~1e-16 m, amplified by the condition of J_a, ~1e3).
#include <doctest/doctest.h>

#include <limits>
#include <random>

#include "kinsynth/runtime/runtime.hpp"
#include "planar2r_closed_form.hpp"
#include "redundant_planar2r.hpp"
#include "synthetic_measurements.hpp"

namespace kinsynth {
namespace {

using runtime::IdentificationOptions;
using runtime::Method;
using runtime::StopReason;

// Errors of a few millimetres and milliradians, as on a real arm.
template <class K>
runtime::ParameterVector<K> true_parameters(std::mt19937& rng) {
  std::uniform_real_distribution<double> error(-0.005, 0.005);
  runtime::ParameterVector<K> p = testing::nominal<K>();
  for (int i = 0; i < K::parameter_count; ++i) p[i] += error(rng);
  return p;
}

template <class K>
void check_noise_free_recovery(Method method, std::mt19937& rng) {
  const auto truth = true_parameters<K>(rng);
  const auto q = testing::random_configurations<K>(20, 2.5, rng);
  const auto g = testing::simulate<K>(q, truth, 0.0, rng);
  runtime::IdentificationWorkspace<K> ws;
  auto estimate = testing::nominal<K>();
  IdentificationOptions options;
  options.method = method;
  const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws, options);
  INFO(summary.message());
  CHECK(summary.converged());
  CHECK(summary.iterations < 20);
  CHECK(summary.final_cost < 1e-24);
  CHECK(summary.initial_cost > 1e-6);  // the start was genuinely off
  CHECK((estimate - truth).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("noise-free position measurements: the true parameters are recovered to 1e-9") {
  std::mt19937 rng(61);
  for (Method method : {Method::LevenbergMarquardt, Method::GaussNewton}) {
    INFO((method == Method::GaussNewton ? "Gauss-Newton" : "Levenberg-Marquardt"));
    for (int trial = 0; trial < 10; ++trial) check_noise_free_recovery<testing::Planar2rPosition>(method, rng);
  }
}

TEST_CASE("noise-free pose measurements: the orientation residual is a base-frame rotation") {
  std::mt19937 rng(62);
  for (int trial = 0; trial < 10; ++trial) check_noise_free_recovery<testing::Planar2rPose>(Method::LevenbergMarquardt, rng);
}

TEST_CASE("a start far from the truth converges with Levenberg-Marquardt") {
  std::mt19937 rng(63);
  using K = testing::Planar2rPosition;
  runtime::ParameterVector<K> truth = testing::nominal<K>();
  truth << 0.05, -0.03, 0.4, 0.27, -0.5, 0.15;  // 5 cm and ~25 deg off
  const auto q = testing::random_configurations<K>(30, 2.5, rng);
  const auto g = testing::simulate<K>(q, truth, 0.0, rng);
  runtime::IdentificationWorkspace<K> ws;
  auto estimate = testing::nominal<K>();
  const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
  INFO(summary.message());
  CHECK(summary.converged());
  CHECK((estimate - truth).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("the summary message gives the iterations, the reason and the costs") {
  std::mt19937 rng(64);
  using K = testing::Planar2rPosition;
  const auto truth = true_parameters<K>(rng);
  const auto q = testing::random_configurations<K>(20, 2.5, rng);
  const auto g = testing::simulate<K>(q, truth, 1e-4, rng);
  runtime::IdentificationWorkspace<K> ws;
  auto estimate = testing::nominal<K>();
  const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
  const std::string message = summary.message();
  INFO(message);
  CHECK(summary.converged());
  CHECK(summary.measurements == 20);
  CHECK(summary.final_cost < summary.initial_cost);
  CHECK(message.starts_with("converged after " + std::to_string(summary.iterations) + " iterations"));
  CHECK(message.find(runtime::stop_reason_text(summary.reason)) != std::string::npos);
  CHECK(message.find("cost") != std::string::npos);
}

TEST_CASE("the iteration limit is reported as not converged") {
  std::mt19937 rng(65);
  using K = testing::Planar2rPosition;
  const auto q = testing::random_configurations<K>(20, 2.5, rng);
  const auto g = testing::simulate<K>(q, true_parameters<K>(rng), 0.0, rng);
  runtime::IdentificationWorkspace<K> ws;
  auto estimate = testing::nominal<K>();
  IdentificationOptions options;
  options.max_iterations = 1;
  const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws, options);
  CHECK(summary.reason == StopReason::MaxIterations);
  CHECK_FALSE(summary.converged());
  CHECK(summary.message().starts_with("stopped after 1 iterations"));
}

TEST_CASE("semi-identifiable parameters: Gauss-Newton refuses, Levenberg-Marquardt fits the data but claims no convergence") {
  std::mt19937 rng(66);
  using K = testing::RedundantPlanar2r;
  runtime::ParameterVector<K> nominal;
  nominal << 0, 0, 0, 0, 0.25, 0, 0.16;
  runtime::ParameterVector<K> truth = nominal;
  truth << 0.002, -0.001, 0.003, 0.004, 0.251, -0.002, 0.158;
  const auto q = testing::random_configurations<K>(20, 2.5, rng);
  const auto g = testing::simulate<K>(q, truth, 0.0, rng);
  runtime::IdentificationWorkspace<K> ws;
  {
    auto estimate = nominal;
    IdentificationOptions options;
    options.method = Method::GaussNewton;
    const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws, options);
    INFO(summary.message());
    CHECK(summary.reason == StopReason::SingularNormalEquations);
    CHECK(estimate == nominal);
  }
  {
    auto estimate = nominal;
    const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
    INFO(summary.message());
    // The data are fitted, but the estimate is not unique: the rank rule
    // finds J_a of rank 6 of 7, so no convergence is claimed.
    CHECK_FALSE(summary.converged());
    CHECK(summary.reason == StopReason::NotIdentifiable);
    CHECK(summary.rank.rank == 6);
    CHECK(summary.fault() == runtime::Fault::Model);
    CHECK(summary.message().find("rank 6 of 7") != std::string::npos);
    CHECK(summary.final_cost < 1e-20);
    // Only the sum Rz0 + dq1 is determined, and it is right.
    CHECK(std::abs((estimate[2] + estimate[3]) - (truth[2] + truth[3])) < 1e-9);
    for (int i : {0, 1, 4, 5, 6}) CHECK(std::abs(estimate[i] - truth[i]) < 1e-9);
  }
}

TEST_CASE("invalid input is reported, not iterated on") {
  using K = testing::Planar2rPosition;
  runtime::IdentificationWorkspace<K> ws;
  auto estimate = testing::nominal<K>();
  std::mt19937 rng(67);
  const auto q = testing::random_configurations<K>(5, 1.0, rng);
  SUBCASE("different numbers of joint samples and measurements") {
    const runtime::MeasurementSamples<K> g = runtime::MeasurementSamples<K>::Zero(3, 4);
    const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
    CHECK(summary.reason == StopReason::InvalidInput);
    CHECK(summary.message() == "identification not run: the joint samples and the measurements differ in number");
  }
  SUBCASE("fewer coordinates than parameters") {
    const auto summary = runtime::identify_parameters<K>(q.leftCols(1), runtime::MeasurementSamples<K>::Zero(3, 1),
                                                         estimate, ws);
    CHECK(summary.reason == StopReason::InvalidInput);
    CHECK(summary.message().find("fewer measured coordinates than parameters") != std::string::npos);
  }
  SUBCASE("a measurement that is not a number") {
    runtime::MeasurementSamples<K> g = runtime::MeasurementSamples<K>::Zero(3, 5);
    g(1, 3) = std::nan("");
    const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
    CHECK(summary.reason == StopReason::InvalidInput);
    CHECK(summary.bad_measurement == 3);
    CHECK(summary.fault() == runtime::Fault::Data);
    CHECK(summary.message().find("measurement 4: a joint value or a measured coordinate is not finite") !=
          std::string::npos);
  }
  SUBCASE("a finite measurement whose squared residual overflows") {
    runtime::MeasurementSamples<K> g = runtime::MeasurementSamples<K>::Zero(3, 5);
    g(0, 2) = 1e308;
    const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
    CHECK(summary.reason == StopReason::InvalidInput);
    CHECK_FALSE(summary.converged());
    CHECK(summary.bad_measurement == 2);
    CHECK(summary.message().find("measurement 3: its residual at the starting parameters is not finite") !=
          std::string::npos);
  }
  SUBCASE("a starting value that is not finite") {
    estimate[1] = std::numeric_limits<double>::infinity();
    const auto summary = runtime::identify_parameters<K>(q, runtime::MeasurementSamples<K>::Zero(3, 5), estimate, ws);
    CHECK(summary.reason == StopReason::InvalidStart);
    CHECK(summary.fault() == runtime::Fault::StartingModel);
    CHECK(summary.message().find("starting parameter 2") != std::string::npos);
    estimate = testing::nominal<K>();
  }
  CHECK(estimate == testing::nominal<K>());
}

}  // namespace
}  // namespace kinsynth
