// The numeric kinematics takes its vectors by Eigen::Ref, so a column of a
// matrix of configurations is used in place: evaluating forward kinematics
// and both Jacobians at every column of such a matrix, into a workspace and
// outputs sized once, makes no heap allocation (counted by
// support/malloc_counter.cpp).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>

#include <Eigen/Core>

#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "parse/parser.hpp"
#include "support/malloc_counter.hpp"

namespace kinsynth {
namespace {

TEST_CASE("the counter sees an allocation") {
  REQUIRE(testing::heap_allocations_counted());
  // A copy of a column, what a `const Eigen::VectorXd&` parameter makes of a
  // `.col(i)` argument. Its address escapes, as it would into a call, so the
  // compiler cannot leave the allocation out.
  const Eigen::MatrixXd m = Eigen::MatrixXd::Ones(6, 4);
  const long before = testing::heap_allocations();
  {
    const Eigen::VectorXd column = m.col(2);
    const double* volatile escaped = column.data();
    CHECK(escaped[5] == 1.0);
  }
  CHECK(testing::heap_allocations() - before == 1);
}

TEST_CASE("kinematics at the columns of a matrix does not allocate") {
  // Revolute and prismatic joints, translations and rotations between them.
  const Model model = parse_model(
      "robot arm\n"
      "chain Rz(q1) [Tz Rx]_1 Ry(q2) [Tx Ty Rz]_2 Tz(q3) [Tx Ry]_3 Rx(q4)\n"
      "Tz1 = 0.3 m\nTx2 = 0.4 m\nTx3 = 0.1 m\ntool 0 0 50mm\n",
      "<arm>");
  const auto dof = static_cast<Eigen::Index>(model.dof());
  const auto n = static_cast<Eigen::Index>(model.parameter_count());
  Eigen::MatrixXd configurations = Eigen::MatrixXd::Random(dof, 20);
  Eigen::MatrixXd parameters(n, 2);
  parameters.col(0) = model.nominal_parameters();
  parameters.col(1) = model.nominal_parameters() + Eigen::VectorXd::Constant(n, 1e-3);
  KinematicsWorkspace ws;
  Eigen::MatrixXd J_pose_params(6, n), J_position_params(3, n), J_pose_q(6, dof);
  // Sizes the workspace's frames once.
  chain_frames(model, configurations.col(0), parameters.col(0), ws.frames);

  double sink = 0.0;
  const long before = testing::heap_allocations();
  for (Eigen::Index i = 0; i < configurations.cols(); ++i) {
    const auto q = configurations.col(i);
    const auto params = parameters.col(i % 2);
    chain_frames(model, q, params, ws.frames);
    sink += forward_kinematics(model, q, params).translation().x();
    sink += measured_pose(model, q, params).position.y();
    identification_jacobian(model, q, params, Measurement::Pose, J_pose_params, ws);
    identification_jacobian(model, q, params, Measurement::Position, J_position_params, ws);
    joint_jacobian(model, q, params, Measurement::Pose, J_pose_q, ws);
    sink += factor_value(model, model.factors.front(), q, params);
    sink += J_pose_params(0, 0) + J_position_params(1, 1) + J_pose_q(2, 2);
  }
  CHECK(testing::heap_allocations() - before == 0);
  CHECK(std::isfinite(sink));
}

}  // namespace
}  // namespace kinsynth
