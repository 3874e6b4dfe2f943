// runtime/ on code written by `kinsynth generate`: the paper's reduced
// planar model (eq. 6) with full-pose measurements and the planar 2R
// reference robot with position measurements. Noise-free measurements
// simulated at perturbed parameters are fitted from the nominal values; the
// estimate must match the truth to 1e-9 (see identification_test.cpp for
// why), which also confirms the paper's count: J_a has full rank 14.
#include <doctest/doctest.h>

#include <random>

#include "analysis/rank.hpp"
#include "estimation/least_squares.hpp"
#include "kinsynth/runtime/runtime.hpp"
#include "parse/parser.hpp"
#include "paper_reduced.hpp"
#include "planar2r_position.hpp"
#include "synthetic_measurements.hpp"

namespace kinsynth {
namespace {

template <class K>
void check_recovery(std::mt19937& rng, int measurements) {
  std::uniform_real_distribution<double> error(-0.003, 0.003);
  runtime::ParameterVector<K> truth = testing::nominal<K>();
  for (int i = 0; i < K::parameter_count; ++i) truth[i] += error(rng);
  const auto q = testing::random_configurations<K>(measurements, 2.5, rng);
  const auto g = testing::simulate<K>(q, truth, 0.0, rng);
  runtime::IdentificationWorkspace<K> ws;
  auto estimate = testing::nominal<K>();
  const auto summary = runtime::identify_parameters<K>(q, g, estimate, ws);
  INFO(summary.message());
  CHECK(summary.converged());
  CHECK(summary.final_cost < 1e-24);
  CHECK((estimate - truth).cwiseAbs().maxCoeff() < 1e-9);
  runtime::ParameterMatrix<K> cov;
  CHECK(runtime::parameter_covariance<K>(q, estimate, 1e-4, ws, cov));
}

TEST_CASE("the paper's reduced model (eq. 6), generated, pose measurements: 14 parameters recovered") {
  using K = generated::paper_reduced::Kinematics;
  static_assert(K::parameter_count == 14 && K::measurement_size == 6);
  std::mt19937 rng(91);
  for (int trial = 0; trial < 5; ++trial) check_recovery<K>(rng, 30);
}

TEST_CASE("the planar 2R reference robot, generated, position measurements") {
  using K = generated::planar2r_position::Kinematics;
  static_assert(K::parameter_count == 4 && K::measurement_size == 3);
  std::mt19937 rng(92);
  for (int trial = 0; trial < 5; ++trial) check_recovery<K>(rng, 20);
}

TEST_CASE("identify, the runtime on generated code and the analysis's rank agree on the same data") {
  // The same noisy measurements of the 2R arm through the tool's
  // estimation on the numeric model and through the runtime on the
  // generated code: one solver, so the same verdict and the same estimate
  // to 1e-9; and the rank the solver reports is the analysis's rank of the
  // stacked J_a at the estimate.
  using K = generated::planar2r_position::Kinematics;
  const Model model = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/planar2r.kin");
  REQUIRE(model.free_parameters().size() == static_cast<std::size_t>(K::parameter_count));
  std::mt19937 rng(93);
  runtime::ParameterVector<K> truth = testing::nominal<K>();
  truth += runtime::ParameterVector<K>::Constant(2e-3);
  const auto q = testing::random_configurations<K>(40, 2.5, rng);
  const auto g = testing::simulate<K>(q, truth, 1e-4, rng);
  runtime::IdentificationWorkspace<K> ws;
  auto fast = testing::nominal<K>();
  const auto summary = runtime::identify_parameters<K>(q, g, fast, ws);
  const Observations obs{q, g, {}, {}, {}, {}};
  const EstimationSummary tool = estimate_parameters(model, Measurement::Position, obs);
  INFO(summary.message());
  INFO(tool.message);
  CHECK(summary.converged());
  CHECK(tool.converged);
  CHECK(summary.reason == tool.solver.reason);
  const std::vector<std::size_t> free = model.free_parameters();
  for (int i = 0; i < K::parameter_count; ++i) {
    CHECK(model.parameters[free[static_cast<std::size_t>(i)]].name == K::parameter_names[static_cast<std::size_t>(i)]);
    CHECK(std::abs(tool.parameters[static_cast<Eigen::Index>(free[static_cast<std::size_t>(i)])] - fast[i]) < 1e-9);
  }
  const RankDecision analysis = decide_rank(stacked_jacobian(model, Measurement::Position, q, tool.parameters));
  CHECK(analysis.rank == summary.rank.rank);
  CHECK(analysis.rank == tool.solver.rank.rank);
  CHECK(summary.residual_sigma == doctest::Approx(tool.residual_sigma).epsilon(1e-9));
}

}  // namespace
}  // namespace kinsynth
