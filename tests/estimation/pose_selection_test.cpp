// Pose selection (greedy D-optimal start, then exchanges) and the plan
// criteria. Expected values come from brute force over single exchanges
// with the criteria evaluated directly, and from independent random plans.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/joint_sampling.hpp"
#include "error/error.hpp"
#include "estimation/plan_quality.hpp"
#include "estimation/pose_selection.hpp"
#include "parse/parser.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;

namespace {

Eigen::MatrixXd rows_of(const Eigen::MatrixXd& J, Eigen::Index rows, const std::vector<Eigen::Index>& which) {
  Eigen::MatrixXd out(rows * static_cast<Eigen::Index>(which.size()), J.cols());
  for (std::size_t k = 0; k < which.size(); ++k)
    out.middleRows(rows * static_cast<Eigen::Index>(k), rows) = J.middleRows(rows * which[k], rows);
  return out;
}

// A SCARA-like arm with lengths and angles mixed, so that the column
// scaling matters for A and E: its reduced model for position measurements.
Model small_model() {
  const Model nominal = parse_model(
      "chain [Tz]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2 Tz(q3)\nTz0 = 0.4 m\nTx1 = 0.25 m\nTx2 = 0.16 m\n"
      "limits q1 -150deg 150deg\nlimits q2 -120deg 120deg\nlimits q3 -0.2 m 0 m\ntool 0.03 0 -0.05 m\n",
      "small");
  return synthesize(nominal, MeasurementSpec{MeasurementKind::Position, std::nullopt}, SynthesisOptions{}).reduced;
}

}  // namespace

TEST_CASE("the exchange never lowers the criterion, and ends where no single exchange improves") {
  const Model model = small_model();
  const MeasurementSpec spec{MeasurementKind::Position, std::nullopt};
  const Eigen::MatrixXd candidates = sample_configurations(model, 60, 3);
  const AggregatedJacobian a = aggregated_jacobian_at(model, spec, candidates);
  const Eigen::VectorXd scale = reference_column_scale(a.J, 3);
  for (DesignCriterion c : {DesignCriterion::D, DesignCriterion::A, DesignCriterion::E}) {
    CAPTURE(design_criterion_name(c));
    PoseSelectionOptions o;
    o.poses = 8;
    o.criterion = c;
    std::vector<double> reported;
    o.progress = [&](const PoseSelectionProgress& p) { reported.push_back(p.value); };
    const PoseSelection s = select_poses(a.J, 3, scale, o);
    REQUIRE(std::isfinite(s.value));
    REQUIRE(s.converged);
    REQUIRE(s.chosen.size() == 8);
    for (std::size_t k = 1; k < s.history.size(); ++k) CHECK(s.history[k] > s.history[k - 1]);
    for (std::size_t k = 1; k < reported.size(); ++k) CHECK(reported[k] >= reported[k - 1]);
    CHECK(s.value >= s.greedy_value);
    // The reported value is the plan's criterion, evaluated afresh.
    CHECK(plan_criterion(c, rows_of(a.J, 3, s.chosen), scale) == doctest::Approx(s.value).epsilon(1e-10));
    // Brute force: no exchange of one chosen pose for an unchosen one raises
    // the criterion (evaluated directly, without the rank updates).
    std::vector<bool> used(60, false);
    for (Eigen::Index i : s.chosen) used[static_cast<std::size_t>(i)] = true;
    double best_swap = -INFINITY;
    for (std::size_t slot = 0; slot < s.chosen.size(); ++slot) {
      for (Eigen::Index j = 0; j < 60; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        std::vector<Eigen::Index> trial = s.chosen;
        trial[slot] = j;
        best_swap = std::max(best_swap, plan_criterion(c, rows_of(a.J, 3, trial), scale));
      }
    }
    CHECK(best_swap <= s.value + 1e-9 * std::max(1.0, std::abs(s.value)));
  }
}

TEST_CASE("a 60-pose D-optimal PUMA-560 plan beats 60 random poses on det and on the worst predicted sigma") {
  const Model puma = load_model(KINSYNTH_ROBOTS_DIR "/puma560.kin");
  const MeasurementSpec spec{MeasurementKind::Position, std::nullopt};
  const Model reduced = synthesize(puma, spec, SynthesisOptions{}).reduced;
  const Eigen::MatrixXd candidates = sample_configurations(reduced, 1200, 11);
  const AggregatedJacobian a = aggregated_jacobian_at(reduced, spec, candidates);
  const Eigen::VectorXd scale = reference_column_scale(a.J, 3);
  PoseSelectionOptions o;
  o.poses = 60;
  const PoseSelection s = select_poses(a.J, 3, scale, o);
  Eigen::MatrixXd chosen(reduced.dof(), 60);
  for (int k = 0; k < 60; ++k) chosen.col(k) = candidates.col(s.chosen[static_cast<std::size_t>(k)]);
  const PlanQuality best = assess_plan(reduced, spec, chosen, DesignCriterion::D, scale, 0.2e-3);
  REQUIRE(best.identifiable);
  // Random plans from other seeds than the candidates'.
  for (std::uint64_t seed : {101, 202, 303}) {
    CAPTURE(seed);
    const PlanQuality random =
        assess_plan(reduced, spec, sample_configurations(reduced, 60, seed), DesignCriterion::D, scale, 0.2e-3);
    REQUIRE(random.identifiable);
    CHECK(best.criterion > random.criterion);
    CHECK(best.sigma.maxCoeff() < random.sigma.maxCoeff());
  }
}

TEST_CASE("the predicted sigma equals sigma sqrt(diag((J^T J)^-1)) and the criteria have their meaning") {
  const Model model = small_model();
  const MeasurementSpec spec{MeasurementKind::Position, std::nullopt};
  const Eigen::MatrixXd plan = sample_configurations(model, 20, 5);
  const AggregatedJacobian a = aggregated_jacobian_at(model, spec, plan);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(a.J.cols());
  const PlanQuality q = assess_plan(model, spec, plan, DesignCriterion::D, ones, 0.1);
  REQUIRE(q.identifiable);
  const Eigen::MatrixXd info = a.J.transpose() * a.J;
  const Eigen::MatrixXd cov = 0.01 * info.inverse();
  for (Eigen::Index c = 0; c < cov.rows(); ++c) CHECK(q.sigma[c] == doctest::Approx(std::sqrt(cov(c, c))).epsilon(1e-8));
  CHECK(q.criterion == doctest::Approx(std::log(info.determinant())).epsilon(1e-10));
  CHECK(plan_criterion(DesignCriterion::A, a.J, ones) == doctest::Approx(-info.inverse().trace()).epsilon(1e-8));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(info);
  CHECK(plan_criterion(DesignCriterion::E, a.J, ones) == doctest::Approx(eig.eigenvalues()[0]).epsilon(1e-8));
}

TEST_CASE("relative measurements: the selection includes the measuring frame's columns") {
  const Model model = small_model();
  const MeasurementSpec spec{MeasurementKind::RelativePosition, std::nullopt};
  const SynthesisResult reduced = synthesize(model, spec, SynthesisOptions{});
  const Eigen::MatrixXd candidates = sample_configurations(reduced.reduced, 200, 8);
  const AggregatedJacobian a = aggregated_jacobian_at(reduced.reduced, spec, candidates);
  REQUIRE(a.measuring_frame_columns == 6);
  PoseSelectionOptions o;
  o.poses = 12;
  const PoseSelection s = select_poses(a.J, 3, reference_column_scale(a.J, 3), o);
  Eigen::MatrixXd chosen(model.dof(), 12);
  for (int k = 0; k < 12; ++k) chosen.col(k) = candidates.col(s.chosen[static_cast<std::size_t>(k)]);
  const PlanQuality q = assess_plan(reduced.reduced, spec, chosen, DesignCriterion::D, reference_column_scale(a.J, 3), 1e-4);
  CHECK(q.identifiable);
  CHECK(q.sigma.size() == a.J.cols());
}

TEST_CASE("impossible selections are refused") {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Random(30, 4);
  const Eigen::VectorXd scale = reference_column_scale(J, 3);
  PoseSelectionOptions o;
  o.poses = 11;
  CHECK_THROWS_AS(select_poses(J, 3, scale, o), kinsynth::InputError);  // 10 candidates
  o.poses = 1;
  CHECK_THROWS_AS(select_poses(J, 3, scale, o), kinsynth::InputError);  // 3 values for 4 unknowns
  Eigen::MatrixXd zero = J;
  zero.col(2).setZero();
  CHECK_THROWS_AS(reference_column_scale(zero, 3), kinsynth::InputError);
  CHECK_FALSE(parse_design_criterion("x").has_value());
  CHECK(parse_design_criterion("e") == DesignCriterion::E);
}
