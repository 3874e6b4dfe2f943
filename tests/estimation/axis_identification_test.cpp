// Closed-form axis identification (paper 5.2) on simulated measurements of
// a PUMA-560 whose geometry is off nominal: the identified chain (eq. 16-17)
// must reproduce the true tool positions everywhere, since moving one joint
// at a time from the zero configuration determines the product of
// exponentials exactly.
#include <doctest/doctest.h>

#include <random>

#include "estimation/axis_identification.hpp"
#include "error/error.hpp"
#include "kinematics/forward.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

namespace {

Model robot(const char* name) { return load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + name + ".kin"); }

Eigen::VectorXd perturbed(const Model& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  Eigen::VectorXd p = m.nominal_parameters();
  for (Eigen::Index i = 0; i < p.size(); ++i) p[i] += u(rng);
  return p;
}

Eigen::Vector3d tool(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& p) {
  return forward_kinematics(m, q, p) * m.tool_point_or_origin();
}

}  // namespace

TEST_CASE("axis identification recovers a circle's centre, axis and radius") {
  // Tool point at radius 0.3 about an axis through c along a, reading offset 0.2 rad.
  const Eigen::Vector3d c(0.1, -0.2, 0.5);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  AxisObservations obs;
  obs.type = JointType::Revolute;
  obs.radius_guess = 0.25;  // deliberately wrong: mu absorbs it
  const int m = 7;
  obs.points.resize(3, m);
  for (int i = 0; i < m; ++i) {
    const double q = -1.0 + 0.35 * i;
    obs.q.push_back(q);
    obs.points.col(i) = c + R * Eigen::Vector3d(0.3 * std::cos(q + 0.2), 0.3 * std::sin(q + 0.2), 0.0);
  }
  const IdentifiedAxis axis = identify_axis(obs);
  CHECK(axis.radius == doctest::Approx(0.3).epsilon(1e-12));
  CHECK((axis.frame.translation() - c).norm() < 1e-12);
  CHECK(std::abs(axis.frame.linear().col(2).dot(R.col(2))) == doctest::Approx(1.0).epsilon(1e-12));
  CHECK(axis.rms_residual < 1e-12);
}

TEST_CASE("axis identification of a prismatic joint finds the line") {
  const Eigen::Vector3d dir = Eigen::Vector3d(0.3, -0.4, 0.866).normalized();
  const Eigen::Vector3d origin(0.2, 0.1, -0.3);
  AxisObservations obs;
  obs.type = JointType::Prismatic;
  obs.points.resize(3, 5);
  for (int i = 0; i < 5; ++i) {
    obs.q.push_back(0.1 * i);
    obs.points.col(i) = origin + dir * (0.1 * i);
  }
  const IdentifiedAxis axis = identify_axis(obs);
  CHECK(axis.scale == doctest::Approx(1.0).epsilon(1e-12));
  CHECK((axis.frame.linear().col(2) - dir).norm() < 1e-12);
  CHECK((axis.frame.translation() - origin).norm() < 1e-12);
}

TEST_CASE("axes identified joint by joint give a model that reproduces the true arm") {
  for (const char* name : {"puma560", "stanford", "scara"}) {
    CAPTURE(name);
    const Model nominal = robot(name);
    std::mt19937_64 rng(11);
    const Eigen::VectorXd truth = perturbed(nominal, rng);
    const auto n = static_cast<Eigen::Index>(nominal.dof());
    std::vector<IdentifiedAxis> axes;
    for (Eigen::Index j = 0; j < n; ++j) {
      AxisObservations obs;
      obs.type = nominal.joints[static_cast<std::size_t>(j)].type;
      obs.points.resize(3, 6);
      for (int i = 0; i < 6; ++i) {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
        q[j] = obs.type == JointType::Revolute ? -1.2 + 0.5 * i : 0.05 * i;
        obs.q.push_back(q[j]);
        obs.points.col(i) = tool(nominal, q, truth);
      }
      axes.push_back(identify_axis(obs));
    }
    const Model identified = model_from_axes(axes, nominal, tool(nominal, Eigen::VectorXd::Zero(n), truth), {}, "identified");
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q(n);
      for (Eigen::Index j = 0; j < n; ++j) q[j] = u(rng) * (nominal.joints[static_cast<std::size_t>(j)].type == JointType::Revolute ? 1.0 : 0.1);
      // Noise-free data: agreement is limited only by rounding (~1e-15 m per operation).
      CHECK((tool(identified, q, identified.nominal_parameters()) - tool(nominal, q, truth)).norm() < 1e-10);
    }
  }
}

TEST_CASE("axis identification rejects unusable readings") {
  AxisObservations obs;
  obs.q = {0.1, 0.1};
  obs.points = Eigen::Matrix3Xd::Zero(3, 2);
  CHECK_THROWS_AS(identify_axis(obs), kinsynth::InputError);
  obs.q = {0.1, 0.1, 0.1};
  obs.points = Eigen::Matrix3Xd::Random(3, 3);
  CHECK_THROWS_AS(identify_axis(obs), kinsynth::InputError);
}

TEST_CASE("two distinct readings cannot fix a revolute axis") {
  AxisObservations obs;
  obs.q = {-1.0, 1.0, -1.0, 1.0};
  obs.points.resize(3, 4);
  for (int i = 0; i < 4; ++i) obs.points.col(i) = Eigen::Vector3d(std::cos(obs.q[static_cast<std::size_t>(i)]), std::sin(obs.q[static_cast<std::size_t>(i)]), 0);
  CHECK_THROWS_WITH_AS(identify_axis(obs), doctest::Contains("three distinct readings"), kinsynth::InputError);
}
