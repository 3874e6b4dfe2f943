// Random arms (random nominal geometry, revolute and prismatic joints): the
// rank equals the paper's closed form, and every relation, substituted back,
// is a null direction of the aggregated Jacobian.
#include <doctest/doctest.h>

#include <Eigen/QR>

#include "analysis/identifiability.hpp"
#include "analysis_fixtures.hpp"

using namespace kinsynth;

namespace {

// |J L| against the size of the terms it sums, sum |L_c| |J_c|: exact
// relations leave rounding (about 1e-15 of that), so 1e-9 has wide margin.
double relative_residual(const Eigen::MatrixXd& J, const Eigen::VectorXd& L) {
  double size = 0.0;
  for (Eigen::Index c = 0; c < J.cols(); ++c) size += std::abs(L[c]) * J.col(c).norm();
  return (J * L).norm() / size;
}

// For a relative rig a relation may leave a motion that the measuring frame
// absorbs: remove the least-squares fit by the frame's columns first.
Eigen::VectorXd residual_beyond_frame(const IdentifiabilityAnalysis& a, const Eigen::VectorXd& motion) {
  if (a.jacobian.measuring_frame_columns == 0) return motion;
  const Eigen::MatrixXd frame = a.jacobian.J.rightCols(a.jacobian.measuring_frame_columns);
  return motion - frame * frame.colPivHouseholderQr().solve(motion);
}

}  // namespace

TEST_CASE("random arms: rank equals the closed form for every rig; relations are null directions") {
  std::mt19937 rng(31);
  int relations_checked = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const testing::RandomArm arm = testing::random_complete_arm(rng, 1 + trial % 6);
    const int r = arm.revolute, p = arm.prismatic;
    for (MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position, MeasurementKind::RelativePose,
                                 MeasurementKind::RelativePosition}) {
      CAPTURE(trial);
      CAPTURE(measurement_name(kind));
      const IdentifiabilityAnalysis a = analyze_identifiability(arm.model, {kind, std::nullopt}, {{0, 1}, true});
      // A random tool point meets no axis: s = 0, and the closed forms read
      // 6+4r+2p, 3+4r+2p, 4r+2p, 4r+2p-3 (paper 5.1, (20), (22), (24)).
      const int expected[] = {6 + 4 * r + 2 * p, 3 + 4 * r + 2 * p, 4 * r + 2 * p, 4 * r + 2 * p - 3};
      CHECK(a.formula.singular == 0);
      if (kind == MeasurementKind::RelativePosition && r == 0 && p == 1) {
        // One prismatic joint: the tool points lie on a line, which leaves
        // the measuring frame's rotation about it free (frame rank 5), so (24)
        // does not apply (it would give -1); nothing of the arm is identifiable.
        CHECK(a.frame_rank == 5);
        CHECK(a.rank() == 0);
        CHECK_FALSE(a.formula_agrees);
        continue;
      }
      CHECK(a.rank() == expected[static_cast<int>(kind)]);
      CHECK(a.decision.decisive());
      const Eigen::MatrixXd J = a.model_jacobian();
      for (const Relation& rel : a.relations) {
        const Eigen::VectorXd L = relation_vector(rel, J.cols());
        const Eigen::VectorXd motion = residual_beyond_frame(a, J * L);
        double size = 0.0;
        for (Eigen::Index c = 0; c < J.cols(); ++c) size += std::abs(L[c]) * J.col(c).norm();
        CHECK(motion.norm() / size < 1e-9);
        ++relations_checked;
      }
      CHECK(static_cast<Eigen::Index>(a.relations.size()) == a.decision.nonzero_columns() - a.rank());
    }
  }
  CHECK(relations_checked > 100);
}

TEST_CASE("reference robots: every relation substituted into J_a gives zero") {
  for (const std::string robot : {"planar2r", "puma560", "stanford"}) {
    for (MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position}) {
      CAPTURE(robot);
      const IdentifiabilityAnalysis a =
          analyze_identifiability(testing::reference_robot(robot), {kind, Eigen::Vector3d(0.01, 0.02, 0.1)});
      const Eigen::MatrixXd J = a.model_jacobian();
      for (const Relation& rel : a.relations) CHECK(relative_residual(J, relation_vector(rel, J.cols())) < 1e-9);
    }
  }
}
