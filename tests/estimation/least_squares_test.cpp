// Parameter refinement by Gauss-Newton (paper 5.3) and its covariance (6.2).
#include <doctest/doctest.h>

#include <numbers>
#include <random>

#include "estimation/experiment_design.hpp"
#include "error/error.hpp"
#include "estimation/least_squares.hpp"
#include "estimation/simulation.hpp"
#include "kinematics/forward.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

namespace {

// The paper's section 7 arm: planar RzRz with base offsets, position only.
Model planar_with_base() {
  return parse_model("chain [Tx Ty]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 250 mm\nTx2 = 160 mm\n");
}

Observations noise_free(const Model& m, Measurement kind, const Eigen::MatrixXd& plan, const Eigen::VectorXd& truth) {
  std::mt19937_64 unused(0);
  return simulate_observations(m, kind, plan, truth, 0.0, unused);
}

}  // namespace

TEST_CASE("noise-free measurements give back the true parameters") {
  const Model m = planar_with_base();
  Eigen::VectorXd truth = m.nominal_parameters();
  truth += Eigen::VectorXd::LinSpaced(truth.size(), -2e-3, 3e-3);
  const Eigen::MatrixXd plan = product_plan({{-1.5, 0.0, 1.5}, {-1.0, 0.5, 2.0}});
  const EstimationSummary s = estimate_parameters(m, Measurement::Position, noise_free(m, Measurement::Position, plan, truth));
  CHECK(s.converged);
  CHECK(s.final_cost < 1e-24);
  // Gauss-Newton converges quadratically on a zero-residual problem:
  // the remaining error is rounding, ~1e-15 relative to 0.25 m.
  CHECK((s.parameters - truth).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(s.message.find("converged") != std::string::npos);
}

TEST_CASE("full-pose refinement of a perturbed PUMA-560 reduced to identifiable terms") {
  // The DH parameters, less d2 (Tz2): axes 2 and 3 are parallel, so d2
  // and d3 enter only as their difference (paper section 3).
  Model m = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
  for (Parameter& p : m.parameters) p.fixed = p.name == "Tz2";
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::MatrixXd plan(6, 40);
  for (Eigen::Index i = 0; i < plan.size(); ++i) plan.data()[i] = u(rng);
  Eigen::VectorXd truth = m.nominal_parameters();
  for (std::size_t i : m.free_parameters()) truth[static_cast<Eigen::Index>(i)] += 1e-3 * u(rng);
  // Identifiability of this set is checked by the estimator itself: it
  // refuses a singular normal matrix, so convergence here also means rank.
  const EstimationSummary s = estimate_parameters(m, Measurement::Pose, noise_free(m, Measurement::Pose, plan, truth));
  CHECK(s.converged);
  CHECK((s.parameters - truth).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("an unidentifiable parameter set is refused with a reason") {
  // Both joint offsets and the base rotation: dq1 and Rz0 act alike.
  const Model m = parse_model("chain [Rz]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 0.25\nTx2 = 0.16\n");
  const Eigen::MatrixXd plan = product_plan({{-1.0, 0.0, 1.0}, {-1.0, 0.5, 2.0}});
  CHECK_THROWS_WITH_AS(estimate_parameters(m, Measurement::Position,
                                           noise_free(m, Measurement::Position, plan, m.nominal_parameters())),
                       doctest::Contains("not identifiable"), kinsynth::InputError);
}

TEST_CASE("the covariance predicts the spread of noisy estimates") {
  const Model m = planar_with_base();
  const Eigen::MatrixXd plan = product_plan({{-1.5, 0.0, 1.5}, {-1.0, 0.5, 2.0}});
  const double sigma = 1e-4;
  const Eigen::MatrixXd cov = parameter_covariance(m, Measurement::Position, plan, sigma);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, sigma);
  const int runs = 400;
  Eigen::VectorXd sq = Eigen::VectorXd::Zero(cov.rows());
  for (int r = 0; r < runs; ++r) {
    Observations obs = noise_free(m, Measurement::Position, plan, m.nominal_parameters());
    for (Eigen::Index i = 0; i < obs.measured.size(); ++i) obs.measured.data()[i] += noise(rng);
    const EstimationSummary s = estimate_parameters(m, Measurement::Position, obs);
    sq += (s.parameters - m.nominal_parameters()).cwiseAbs2();
  }
  // 400 runs estimate a variance to ~7% (sqrt(2/400)); allow 25%.
  const Eigen::VectorXd ratio = (sq / runs).cwiseQuotient(cov.diagonal());
  for (Eigen::Index i = 0; i < ratio.size(); ++i) {
    CHECK(ratio[i] > 0.75);
    CHECK(ratio[i] < 1.25);
  }
}

TEST_CASE("an angle whose nominal value is -180 deg stays beside it as it moves past -180 deg") {
  // Rz1 = -180 deg (as a URDF's -y axis or a flipped frame gives it), truly
  // 1 mrad further: the estimate is -pi - 1e-3, within half a turn of the
  // nominal, not the same rotation written as +pi - 1e-3 (a change of
  // 2 pi - 1e-3 from nominal).
  const Model m = parse_model("chain [Tx Ty]_0 Rz(q1) [Tx Rz]_1 Rz(q2) [Tx]_2\nTx1 = 250 mm\nRz1 = -180deg\nTx2 = 160 mm\n");
  Eigen::VectorXd truth = m.nominal_parameters();
  std::size_t rz1 = 0;
  for (std::size_t k = 0; k < m.parameters.size(); ++k)
    if (m.parameters[k].name == "Rz1") rz1 = k;
  REQUIRE(m.parameters[rz1].nominal == doctest::Approx(-std::numbers::pi));
  truth[static_cast<Eigen::Index>(rz1)] -= 1e-3;
  // dq2 would duplicate Rz1 (both turn about the same axis): fixed.
  Model fitted = m;
  for (Parameter& p : fitted.parameters) p.fixed = p.name == "dq2";
  const Eigen::MatrixXd plan = product_plan({{-1.5, 0.0, 1.5}, {-1.0, 0.5, 2.0}});
  const EstimationSummary s =
      estimate_parameters(fitted, Measurement::Position, noise_free(fitted, Measurement::Position, plan, truth));
  REQUIRE(s.converged);
  CHECK(s.parameters[static_cast<Eigen::Index>(rz1)] == doctest::Approx(-std::numbers::pi - 1e-3).epsilon(1e-12));
}
