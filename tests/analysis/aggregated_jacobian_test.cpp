// The aggregated Jacobian (paper eq. 2): every column against a central
// finite difference of the measured quantity, sampling and its errors.
#include <doctest/doctest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "analysis/aggregated_jacobian.hpp"
#include "error/error.hpp"
#include "kinematics/block_decomposition.hpp"
#include "analysis/complete_model.hpp"
#include "analysis_fixtures.hpp"
#include "kinematics/forward.hpp"
#include "model/model_builder.hpp"

using namespace kinsynth;

namespace {

// The observed quantity of one configuration: position of the tool point,
// then (pose) the rotation, both seen from a measuring frame `placement`.
struct Observation {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
};
Observation observe(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& params,
                    const Eigen::Isometry3d& placement = Eigen::Isometry3d::Identity()) {
  const Eigen::Isometry3d end = placement.inverse() * forward_kinematics(model, q, params);
  return {end * model.tool_point_or_origin(), end.linear()};
}

// Central difference of the observation, rows as in the Jacobian: position,
// then the rotation vector of R(+h) R(-h)^T divided by 2h.
Eigen::VectorXd difference(const Observation& plus, const Observation& minus, double h, Eigen::Index rows) {
  Eigen::VectorXd d(rows);
  d.head<3>() = (plus.position - minus.position) / (2 * h);
  if (rows == 6) {
    const Eigen::AngleAxisd turn(plus.rotation * minus.rotation.transpose());
    d.tail<3>() = turn.axis() * turn.angle() / (2 * h);
  }
  return d;
}

// h = 1e-6 leaves truncation error ~h^2 = 1e-12 and rounding ~1e-16/h = 1e-10
// on entries of order one, so 1e-7 separates a right column from a wrong one.
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-7;

}  // namespace

TEST_CASE("every column equals a finite difference of the measured quantity") {
  const Model model = complete_model(testing::reference_robot("puma560"));
  for (MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position, MeasurementKind::RelativePose,
                               MeasurementKind::RelativePosition}) {
    CAPTURE(measurement_name(kind));
    const AggregatedJacobian a = aggregated_jacobian(model, {kind, std::nullopt}, {60, 3});
    const Eigen::Index rows = measurement_rows(observed_quantity(kind));
    REQUIRE(a.J.rows() == 60 * rows);
    REQUIRE(a.J.cols() == 48 + a.measuring_frame_columns);
    CHECK(a.measuring_frame_columns == (is_relative(kind) ? 6 : 0));
    for (Eigen::Index s : {0, 17, 59}) {
      const Eigen::VectorXd q = a.configurations.col(s);
      for (Eigen::Index c = 0; c < a.J.cols(); ++c) {
        CAPTURE(a.column_names[static_cast<std::size_t>(c)]);
        Eigen::VectorXd fd;
        const int p = a.parameter_of_column[static_cast<std::size_t>(c)];
        if (p >= 0) {
          Eigen::VectorXd plus = model.nominal_parameters(), minus = plus;
          plus[p] += kStep;
          minus[p] -= kStep;
          fd = difference(observe(model, q, plus), observe(model, q, minus), kStep, rows);
        } else {
          // The measuring frame's placement M = a block in front of the base;
          // the rig sees M^-1 * tool, so its column is the negated one of the
          // prepended block and spans the same direction.
          BlockValues plus{}, minus{};
          const std::size_t k = static_cast<std::size_t>(c - 48);
          plus[k] = kStep;
          minus[k] = -kStep;
          const Eigen::VectorXd nominal = model.nominal_parameters();
          fd = -difference(observe(model, q, nominal, compose_block(plus)),
                           observe(model, q, nominal, compose_block(minus)), kStep, rows);
        }
        CHECK((a.J.block(s * rows, c, rows, 1) - fd).cwiseAbs().maxCoeff() < kTolerance);
      }
    }
  }
}

TEST_CASE("configurations lie within the limits and depend only on the seed") {
  const Model model = complete_model(testing::reference_robot("puma560"));
  const AggregatedJacobian a = aggregated_jacobian(model, {MeasurementKind::Position, std::nullopt}, {100, 7});
  for (Eigen::Index s = 0; s < a.configurations.cols(); ++s)
    for (std::size_t j = 0; j < model.dof(); ++j) {
      CHECK(a.configurations(static_cast<Eigen::Index>(j), s) >= model.joints[j].lower);
      CHECK(a.configurations(static_cast<Eigen::Index>(j), s) <= model.joints[j].upper);
    }
  const AggregatedJacobian same = aggregated_jacobian(model, {MeasurementKind::Position, std::nullopt}, {100, 7});
  const AggregatedJacobian other = aggregated_jacobian(model, {MeasurementKind::Position, std::nullopt}, {100, 8});
  CHECK(same.J == a.J);
  CHECK((other.configurations - a.configurations).cwiseAbs().maxCoeff() > 0.1);
  // The default m is ten per column and at least 200.
  CHECK(aggregated_jacobian(model, {MeasurementKind::Pose, std::nullopt}, {}).configurations.cols() == 480);
}

TEST_CASE("fixed parameters have no column; a tool point given to the rig overrides the model's") {
  ModelBuilder b("fixed_demo");
  b.add_joint({Motion::Rotation, Axis::Z}, "q1");
  b.add_parameter({Motion::Translation, Axis::X}, 1, 0.3, true);
  b.add_parameter({Motion::Translation, Axis::Y}, 1, 0.0);
  const Model model = std::move(b).build();
  const AggregatedJacobian a = aggregated_jacobian(model, {MeasurementKind::Position, Eigen::Vector3d(0, 0, 0.2)}, {10, 1});
  REQUIRE(a.column_names == std::vector<std::string>{"dq1", "Ty1"});
  // Position rows of dq1: z x (tool point - axis point) with the tool at
  // Rz(q) (0.3, 0, 0.2): (-0.3 sin q, 0.3 cos q, 0).
  const double q = a.configurations(0, 0);
  CHECK(a.J(0, 0) == doctest::Approx(-0.3 * std::sin(q)));
  CHECK(a.J(1, 0) == doctest::Approx(0.3 * std::cos(q)));
  CHECK(a.J(2, 0) == doctest::Approx(0.0));
}

TEST_CASE("too few samples and collapsed joint limits are refused with the offending values") {
  const Model model = complete_model(testing::reference_robot("puma560"));
  try {
    aggregated_jacobian(model, {MeasurementKind::Pose, std::nullopt}, {20, 1});
    FAIL("expected an error");
  } catch (const kinsynth::InputError& e) {
    CHECK(std::string(e.what()).find("too few samples: m = 20") != std::string::npos);
  }
  CHECK_THROWS_AS(aggregated_jacobian(model, {MeasurementKind::Pose, std::nullopt}, {-5, 1}), kinsynth::InputError);

  Model collapsed = model;
  collapsed.joints[2].lower = collapsed.joints[2].upper = 0.4;
  try {
    aggregated_jacobian(collapsed, {MeasurementKind::Pose, std::nullopt}, {});
    FAIL("expected an error");
  } catch (const kinsynth::InputError& e) {
    CHECK(std::string(e.what()).find("joint q3") != std::string::npos);
  }
}
