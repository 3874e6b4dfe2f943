// The whole axis experiment: plan, simulated measurements of an arm whose
// geometry is off nominal, identification of every axis.
#include <doctest/doctest.h>

#include "estimation/axis_experiment.hpp"
#include "estimation/simulation.hpp"
#include "kinematics/forward.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

TEST_CASE("the axis experiment identifies a model that matches the true arm") {
  const Model nominal = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
  std::mt19937_64 rng(21);
  const Eigen::VectorXd truth = perturbed_parameters(nominal, 2e-3, 2e-3, rng);
  const Eigen::MatrixXd plan = axis_experiment_plan(nominal, 5);
  REQUIRE(plan.cols() == 30);
  const Observations obs = simulate_observations(nominal, Measurement::Position, plan, truth, 0.0, rng);
  const AxisExperiment e = identify_axes(nominal, obs);
  REQUIRE(e.axes.size() == 6);
  for (const IdentifiedAxis& a : e.axes) CHECK(a.rms_residual < 1e-12);
  const Eigen::MatrixXd check = random_configurations(nominal, 20, rng);
  for (Eigen::Index i = 0; i < check.cols(); ++i) {
    const Eigen::Vector3d expected = forward_kinematics(nominal, check.col(i), truth) * nominal.tool_point_or_origin();
    const Eigen::Vector3d got =
        forward_kinematics(e.model, check.col(i), e.model.nominal_parameters()) * e.model.tool_point_or_origin();
    CHECK((got - expected).norm() < 1e-10);
  }
  CHECK(e.model.joints[2].variable == "q3");
}

TEST_CASE("with noisy measurements the identified model is accurate to the noise level") {
  const Model nominal = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
  std::mt19937_64 rng(22);
  const Eigen::VectorXd truth = perturbed_parameters(nominal, 2e-3, 2e-3, rng);
  const Observations obs = simulate_observations(nominal, Measurement::Position, axis_experiment_plan(nominal, 12), truth, 1e-5, rng);
  const AxisExperiment e = identify_axes(nominal, obs);
  const Eigen::MatrixXd check = random_configurations(nominal, 20, rng);
  double worst = 0;
  for (Eigen::Index i = 0; i < check.cols(); ++i) {
    const Eigen::Vector3d expected = forward_kinematics(nominal, check.col(i), truth) * nominal.tool_point_or_origin();
    const Eigen::Vector3d got =
        forward_kinematics(e.model, check.col(i), e.model.nominal_parameters()) * e.model.tool_point_or_origin();
    worst = std::max(worst, (got - expected).norm());
  }
  // 10 um noise, axis errors ~ sigma / (r sqrt(m)) amplified by the lever
  // arms of an arm about 1 m long: well under a millimetre, far below the
  // 2 mm / 2 mrad errors of the true geometry.
  CHECK(worst < 2e-4);
}

TEST_CASE("a measurement that moves two joints is refused by number") {
  const Model nominal = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/planar2r.kin");
  Observations obs;
  obs.configurations = Eigen::MatrixXd::Zero(2, 4);
  obs.configurations(0, 0) = 0.1;
  obs.configurations(0, 1) = 0.2;
  obs.configurations(0, 2) = 0.3;
  obs.configurations(1, 2) = 0.3;
  obs.measured = Eigen::MatrixXd::Zero(3, 4);
  CHECK_THROWS_WITH_AS(identify_axes(nominal, obs), doctest::Contains("measurement 3 moves both q1 and q2"),
                       std::invalid_argument);
}
