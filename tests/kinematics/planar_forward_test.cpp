// Forward kinematics of the planar 2R arm and the SCARA against their
// closed forms, at nominal and at perturbed parameter values. Same 1e-12
// tolerance as dh_forward_test.cpp, for the same reason.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "parse/parser.hpp"
#include "support/random_model.hpp"

namespace kinsynth {
namespace {

constexpr double tolerance = 1e-12;

Model robot(const std::string& name) { return load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + name + ".kin"); }

double value(const Model& m, const Eigen::VectorXd& p, std::string_view name) {
  return p[static_cast<Eigen::Index>(*m.find_parameter(name))];
}

Eigen::Matrix3d rotation_z(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

TEST_CASE("planar 2R: x = a1 cos t1 + a2 cos(t1 + t2), y likewise with sin, R = Rz(t1 + t2)") {
  const Model m = robot("planar2r");
  std::mt19937 rng(21);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd p = trial == 0 ? m.nominal_parameters() : testing::perturbed_parameters(m, rng);
    const Eigen::VectorXd q = testing::random_joint_values(m, rng);
    const double t1 = q[0] + value(m, p, "dq1"), t12 = t1 + q[1] + value(m, p, "dq2");
    const double a1 = value(m, p, "Tx1"), a2 = value(m, p, "Tx2");
    const Eigen::Isometry3d T = forward_kinematics(m, q, p);
    const Eigen::Vector3d expected(a1 * std::cos(t1) + a2 * std::cos(t12), a1 * std::sin(t1) + a2 * std::sin(t12), 0);
    CHECK((T.translation() - expected).norm() < tolerance);
    CHECK((T.linear() - rotation_z(t12)).cwiseAbs().maxCoeff() < tolerance);
  }
}

TEST_CASE("planar 2R with the arm folded: q = (90, -90) deg puts the tool at (a2, a1)") {
  const Model m = robot("planar2r");
  Eigen::VectorXd q(2);
  q << std::acos(-1.0) / 2, -std::acos(-1.0) / 2;
  const Eigen::Vector3d p = forward_kinematics(m, q, m.nominal_parameters()).translation();
  CHECK((p - Eigen::Vector3d(0.16, 0.25, 0)).norm() < tolerance);
}

TEST_CASE("SCARA: planar 2R in x, y, height h0 + q3 plus the tool offset, R = Rz(t1 + t2 + t4)") {
  const Model m = robot("scara");
  REQUIRE(m.tool_point.has_value());
  const double tool_z = m.tool_point->z();
  CHECK(tool_z == doctest::Approx(-0.05).epsilon(1e-15));
  std::mt19937 rng(22);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd p = trial == 0 ? m.nominal_parameters() : testing::perturbed_parameters(m, rng);
    const Eigen::VectorXd q = testing::random_joint_values(m, rng);
    const double t1 = q[0] + value(m, p, "dq1"), t12 = t1 + q[1] + value(m, p, "dq2");
    const double t124 = t12 + q[3] + value(m, p, "dq4");
    const double a1 = value(m, p, "Tx1"), a2 = value(m, p, "Tx2");
    const double z = value(m, p, "Tz0") + q[2] + value(m, p, "dq3");
    const MeasuredPose pose = measured_pose(m, q, p);
    const Eigen::Vector3d expected(a1 * std::cos(t1) + a2 * std::cos(t12), a1 * std::sin(t1) + a2 * std::sin(t12),
                                   z + tool_z);
    CHECK((pose.position - expected).norm() < tolerance);
    CHECK((pose.rotation - rotation_z(t124)).cwiseAbs().maxCoeff() < tolerance);
  }
}

}  // namespace
}  // namespace kinsynth
