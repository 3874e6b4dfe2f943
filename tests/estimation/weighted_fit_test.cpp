// Weighted least squares: per-measurement weights and per-coordinate
// scales reach the solver's residuals.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "estimation/calibration.hpp"
#include "estimation/experiment_design.hpp"
#include "estimation/least_squares.hpp"
#include "estimation/point_registration.hpp"
#include "estimation/simulation.hpp"
#include "kinematics/block_decomposition.hpp"
#include "kinematics/jacobian.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

namespace {

Model planar_with_base() {
  return parse_model("chain [Tx Ty]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 250 mm\nTx2 = 160 mm\n");
}

Observations noisy(const Model& m, long count, unsigned seed) {
  std::mt19937_64 rng(seed);
  Eigen::VectorXd truth = m.nominal_parameters();
  truth += Eigen::VectorXd::LinSpaced(truth.size(), -2e-3, 3e-3);
  return simulate_observations(m, Measurement::Position, random_configurations(m, count, rng), truth, 1e-4, rng);
}

// The measurements with column i repeated `times[i]` times.
Observations repeated(const Observations& o, const std::vector<int>& times) {
  Observations out;
  long total = 0;
  for (int t : times) total += t;
  out.configurations.resize(o.configurations.rows(), total);
  out.measured.resize(o.measured.rows(), total);
  long k = 0;
  for (Eigen::Index i = 0; i < o.configurations.cols(); ++i)
    for (int t = 0; t < times[static_cast<std::size_t>(i)]; ++t, ++k) {
      out.configurations.col(k) = o.configurations.col(i);
      out.measured.col(k) = o.measured.col(i);
    }
  return out;
}

}  // namespace

TEST_CASE("an integer weight w fits as the measurement repeated w times") {
  // sum_i w_i |r_i|^2 with w_i = n_i is the plain sum over the repeated
  // rows: the same normal equations, hence the same optimum.
  const Model m = planar_with_base();
  Observations o = noisy(m, 12, 5);
  std::vector<int> times(12, 1);
  times[2] = 3;
  times[7] = 5;
  o.weights = Eigen::VectorXd::Ones(12);
  o.weights[2] = 3;
  o.weights[7] = 5;
  const EstimationSummary weighted = estimate_parameters(m, Measurement::Position, o);
  const EstimationSummary copies = estimate_parameters(m, Measurement::Position, repeated(o, times));
  Observations unweighted = o;
  unweighted.weights.resize(0);
  const EstimationSummary plain = estimate_parameters(m, Measurement::Position, unweighted);
  REQUIRE(weighted.converged);
  REQUIRE(copies.converged);
  CHECK((weighted.parameters - copies.parameters).cwiseAbs().maxCoeff() < 1e-12);
  // ... and the weights matter: without them the estimate moves by far
  // more than the agreement above.
  CHECK((weighted.parameters - plain.parameters).cwiseAbs().maxCoeff() > 1e-7);
}

TEST_CASE("per-coordinate scales: the estimate zeroes the gradient of the scaled cost") {
  // At the optimum of sum_i |S r_i|^2, J^T S^2 r = 0 with J the Jacobian of
  // the residuals, taken here by central differences (a second method).
  const Model m = planar_with_base();
  Observations o = noisy(m, 15, 9);
  o.coordinate_scale = Eigen::Vector3d(1.0, 0.1, 1.0);  // y ten times less certain
  const EstimationSummary s = estimate_parameters(m, Measurement::Position, o);
  REQUIRE(s.converged);
  const std::vector<std::size_t> free = m.free_parameters();
  const auto gradient = [&](const Eigen::VectorXd& scale) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(free.size()));
    const Eigen::MatrixXd r = measurement_residuals(m, Measurement::Position, o, s.parameters);
    for (std::size_t c = 0; c < free.size(); ++c) {
      const double h = 1e-6;
      Eigen::VectorXd up = s.parameters, down = s.parameters;
      up[static_cast<Eigen::Index>(free[c])] += h;
      down[static_cast<Eigen::Index>(free[c])] -= h;
      const Eigen::MatrixXd dr = (measurement_residuals(m, Measurement::Position, o, up) -
                                  measurement_residuals(m, Measurement::Position, o, down)) /
                                 (2 * h);
      g[static_cast<Eigen::Index>(c)] = (scale.cwiseAbs2().asDiagonal() * dr).cwiseProduct(r).sum();
    }
    return g;
  };
  const Eigen::VectorXd scaled = gradient(o.coordinate_scale), unscaled = gradient(Eigen::Vector3d::Ones());
  // The plain gradient at the weighted optimum is not zero (the test could
  // fail), the weighted one is, to the differences' truncation.
  CHECK(unscaled.cwiseAbs().maxCoeff() > 1e-9);
  CHECK(scaled.cwiseAbs().maxCoeff() < 1e-3 * unscaled.cwiseAbs().maxCoeff());
  // The solver's residuals are the scaled ones.
  const Eigen::MatrixXd w = weighted_residuals(m, Measurement::Position, o, s.parameters);
  const Eigen::MatrixXd r = measurement_residuals(m, Measurement::Position, o, s.parameters);
  CHECK((w.row(1) - 0.1 * r.row(1)).cwiseAbs().maxCoeff() < 1e-18);
  CHECK(w.row(0) == r.row(0));
}

TEST_CASE("the closed-form placement start weighs the measurements: a distrusted wrong point does not move it") {
  // A UR5 measured exactly from a tracker at a known place, one point
  // 0.3 m off. The weighted registration minimises sum w_i |g_i - M p_i|^2
  // in closed form: with the wrong point's weight 1e-12 against 1 it moves
  // the centroid by about 0.3 m * 1e-12 / 20, so the start is the truth to
  // rounding; with equal weights the centroid alone moves by 0.3 m / 20.
  const Model robot = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/ur5.kin");
  const BlockValues truth{0.8, -1.1, 0.35, 0.4, -0.7, 2.6};
  const Eigen::Isometry3d M = compose_block(truth);
  std::mt19937_64 rng(17);
  Observations o;
  o.configurations = random_configurations(robot, 20, rng);
  o.measured.resize(3, 20);
  for (Eigen::Index i = 0; i < 20; ++i)
    o.measured.col(i) = M * measured_pose(robot, o.configurations.col(i), robot.nominal_parameters()).position;
  o.measured(0, 19) += 0.3;
  const auto distance = [&](const BlockValues& v) {
    double d = 0;
    for (std::size_t k = 0; k < 6; ++k) d = std::max(d, std::abs(v[k] - truth[k]));
    return d;
  };
  o.weights = Eigen::VectorXd::Ones(20);
  o.weights[19] = 1e-12;
  CHECK(distance(register_measuring_frame(robot, o)) < 1e-9);
  o.weights = Eigen::VectorXd::Ones(20);
  CHECK(distance(register_measuring_frame(robot, o)) > 1e-3);
}

TEST_CASE("a weighted registration equals the unweighted one of the points repeated by their weight") {
  // sum_i w_i |g_i - mu R p_i - t|^2 with w_i = n_i is the plain sum over
  // the repeated points: the same centroids and cross-covariance.
  std::mt19937_64 rng(23);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix3Xd p(3, 6), g(3, 6);
  for (Eigen::Index i = 0; i < 6; ++i) {
    p.col(i) = Eigen::Vector3d(n(rng), n(rng), n(rng));
    g.col(i) = Eigen::Vector3d(n(rng), n(rng), n(rng));  // no exact fit: the weights matter
  }
  const std::vector<int> times{1, 3, 1, 2, 1, 4};
  Eigen::Matrix3Xd pr(3, 12), gr(3, 12);
  Eigen::VectorXd w(6);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < 6; ++i) {
    w[i] = times[static_cast<std::size_t>(i)];
    for (int t = 0; t < times[static_cast<std::size_t>(i)]; ++t, ++k) {
      pr.col(k) = p.col(i);
      gr.col(k) = g.col(i);
    }
  }
  for (const bool scale : {false, true}) {
    const PointRegistration weighted = register_points(p, g, scale, w), copies = register_points(pr, gr, scale);
    CHECK((weighted.rotation - copies.rotation).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((weighted.translation - copies.translation).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(std::abs(weighted.scale - copies.scale) < 1e-12);
    CHECK(std::abs(weighted.rms_residual - copies.rms_residual) < 1e-12);
    CHECK((weighted.rotation - register_points(p, g, scale).rotation).cwiseAbs().maxCoeff() > 1e-6);
  }
  CHECK_THROWS_AS(register_points(p, g, false, Eigen::VectorXd::Ones(5)), InputError);
  Eigen::VectorXd bad = w;
  bad[2] = 0;
  CHECK_THROWS_AS(register_points(p, g, false, bad), InputError);
}
