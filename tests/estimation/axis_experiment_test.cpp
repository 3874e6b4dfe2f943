// The whole axis experiment: plan, simulated measurements of an arm whose
// geometry is off nominal, identification of every axis.
#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

#include "estimation/axis_experiment.hpp"
#include "error/error.hpp"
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

namespace {

// The worst tool-point distance between the identified model and the true
// arm over random configurations within the limits.
double worst_against_truth(const Model& nominal, const Eigen::VectorXd& truth, const AxisExperiment& e,
                           std::mt19937_64& rng) {
  const Eigen::MatrixXd check = random_configurations(nominal, 20, rng);
  double worst = 0;
  for (Eigen::Index i = 0; i < check.cols(); ++i) {
    const Eigen::Vector3d expected = forward_kinematics(nominal, check.col(i), truth) * nominal.tool_point_or_origin();
    const Eigen::Vector3d got =
        forward_kinematics(e.model, check.col(i), e.model.nominal_parameters()) * e.model.tool_point_or_origin();
    worst = std::max(worst, (got - expected).norm());
  }
  return worst;
}

// The worst tool-point error over 20 random configurations of the model the
// axis experiment identifies from measurements with this noise, the true
// arm `nominal` with its geometry off by up to 2 mm / 2 mrad.
double worst_axis_model_error(const Model& nominal, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd truth = perturbed_parameters(nominal, 2e-3, 2e-3, rng);
  const Observations obs = simulate_observations(nominal, Measurement::Position, axis_experiment_plan(nominal, 12), truth, noise, rng);
  return worst_against_truth(nominal, truth, identify_axes(nominal, obs), rng);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("with noisy measurements the identified model is accurate to the noise level") {
  const Model nominal = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
  const double worst = worst_axis_model_error(nominal, 1e-5, 22);
  // 10 um noise, axis errors ~ sigma / (r sqrt(m)) with radii down to a few
  // centimetres near the wrist, amplified by the lever arms of an arm about
  // 1 m long and summed over six axes: under a millimetre, below the 2 mm /
  // 2 mrad errors of the true geometry. The worst error over the check
  // configurations varies with the draws by a factor of ten (34 seeds:
  // from 0.06 to 0.99 mm, median 0.27 mm), so one run is held to the
  // millimetre, not to a typical value.
  CHECK(worst < 1e-3);
}


TEST_CASE("over many draws the axis model's error is typically a tenth of a millimetre and linear in the noise") {
  // One run varies by a factor of ten with the draws; the median over 15
  // seeds does not. Axis errors ~ sigma / (r sqrt(m)), r >= 4 cm here, times
  // lever arms under a metre: about 0.1 mm at 10 um noise for the worst
  // configuration. The closed-form axis fit is, to first order, linear in
  // the noise, and each seed draws the same standard normals at both noise
  // levels, so a tenth of the noise gives a tenth of the error up to
  // second-order terms (noise / radius ~ 1e-4): within 10 %.
  Model nominal = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
  // Off axis 6, so that its circle is centimetres wide whatever the draws.
  nominal.tool_point = Eigen::Vector3d(0.04, 0.02, 0.1);
  std::vector<double> at_10um, at_1um;
  for (std::uint64_t seed = 100; seed < 115; ++seed) {
    at_10um.push_back(worst_axis_model_error(nominal, 1e-5, seed));
    at_1um.push_back(worst_axis_model_error(nominal, 1e-6, seed));
  }
  const double typical = median(at_10um);
  INFO("median worst error: " << typical << " m at 10 um noise, " << median(at_1um) << " m at 1 um");
  CHECK(typical < 1e-4);
  CHECK(typical / median(at_1um) == doctest::Approx(10).epsilon(0.1));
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
                       kinsynth::InputError);
}

TEST_CASE("a model without joints is refused, not dereferenced") {
  const Model fixed = parse_model("chain [Tx Ty]_1\nTx1 = 0.3\n");
  Observations obs;
  obs.configurations = Eigen::MatrixXd::Zero(0, 3);
  obs.measured = Eigen::MatrixXd::Zero(3, 3);
  CHECK_THROWS_WITH_AS(identify_axes(fixed, obs), doctest::Contains("the model has no joints"), kinsynth::InputError);
}

TEST_CASE("a prismatic joint whose readings do not move the tool point is refused") {
  const Model arm = parse_model("chain Rz(q1) [Tx]_1 Tz(s)\nTx1 = 0.3\n");
  const Eigen::MatrixXd plan = axis_experiment_plan(arm, 4);
  std::mt19937_64 rng(3);
  Observations obs = simulate_observations(arm, Measurement::Position, plan, arm.nominal_parameters(), 0.0, rng);
  // The rows that move s report the tool point at s = 0: a slide that is not
  // connected, or a column copied wrongly.
  Eigen::Vector3d home = Eigen::Vector3d::Constant(std::nan(""));
  for (Eigen::Index i = 0; i < plan.cols(); ++i)
    if (plan.col(i).isZero()) home = obs.measured.col(i).head<3>();
  REQUIRE(home.allFinite());  // the plan holds the zero configuration (s = 0 is a D-optimal reading)
  for (Eigen::Index i = 0; i < plan.cols(); ++i)
    if (plan(1, i) != 0) obs.measured.col(i).head<3>() = home;
  CHECK_THROWS_WITH_AS(identify_axes(arm, obs), doctest::Contains("the tool point does not move with s"),
                       kinsynth::InputError);
  // With noise on the copies the slide seems to move by the noise alone.
  std::normal_distribution<double> noise(0.0, 5e-5);
  for (Eigen::Index i = 0; i < plan.cols(); ++i)
    if (plan(1, i) != 0)
      for (int k = 0; k < 3; ++k) obs.measured(k, i) = home[k] + noise(rng);
  CHECK_THROWS_WITH_AS(identify_axes(arm, obs), doctest::Contains("is within the noise of its fit"),
                       kinsynth::InputError);
}

TEST_CASE("an axis through the tool point is not fitted from the noise") {
  // q2's axis passes through the tool point (the origin of the last frame):
  // its readings see the noise only, and a circle fitted to it points
  // anywhere.
  const Model arm = parse_model("chain Rz(q1) [Tx]_1 Ry(q2)\nTx1 = 0.3\n");
  std::mt19937_64 rng(4);
  const Observations obs = simulate_observations(arm, Measurement::Position, axis_experiment_plan(arm, 6),
                                                 arm.nominal_parameters(), 5e-5, rng);
  CHECK_THROWS_WITH_AS(identify_axes(arm, obs), doctest::Contains("motion with q2"), kinsynth::InputError);
  // A tool point 10 cm off that axis is found through the same noise.
  const Model offset = parse_model("chain Rz(q1) [Tx]_1 Ry(q2)\nTx1 = 0.3\ntool 0.1 0 0\n");
  const Observations good = simulate_observations(offset, Measurement::Position, axis_experiment_plan(offset, 6),
                                                  offset.nominal_parameters(), 5e-5, rng);
  const AxisExperiment e = identify_axes(offset, good);
  CHECK(std::abs(e.axes[1].frame.linear().col(2).normalized().y()) > 0.999);
}


TEST_CASE("a joint whose limits exclude zero rests elsewhere, and the model still reads the joints' own values") {
  // The PUMA-560's elbow limited to [0.5, 2.3] rad: the plan rests it at
  // 1.4 while the others move; the rest is read back from the data, and the
  // model from the axes reproduces the true arm (noise-free data, so to
  // rounding) at configurations within the limits.
  Model nominal = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
  nominal.joints[2].lower = 0.5;
  nominal.joints[2].upper = 2.3;
  const Eigen::VectorXd rest = axis_experiment_rest(nominal);
  CHECK(rest[2] == doctest::Approx(1.4).epsilon(1e-15));
  CHECK(rest.norm() == doctest::Approx(1.4).epsilon(1e-15));
  std::mt19937_64 rng(23);
  const Eigen::VectorXd truth = perturbed_parameters(nominal, 2e-3, 2e-3, rng);
  const Eigen::MatrixXd plan = axis_experiment_plan(nominal, 5);
  for (Eigen::Index i = 0; i < plan.cols(); ++i)
    if (i / 5 != 2) CHECK(plan(2, i) == rest[2]);
  const AxisExperiment e = identify_axes(nominal, simulate_observations(nominal, Measurement::Position, plan, truth, 0.0, rng));
  CHECK((e.rest - rest).norm() == 0.0);
  CHECK(worst_against_truth(nominal, truth, e, rng) < 1e-10);

  // A rest the data choose, where zero was allowed: joint 2 at 0.3 rad.
  Eigen::MatrixXd moved = axis_experiment_plan(load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin"), 5);
  for (Eigen::Index i = 0; i < moved.cols(); ++i)
    if (i / 5 != 1) moved(1, i) = 0.3;
  const Model puma = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
  const AxisExperiment f = identify_axes(puma, simulate_observations(puma, Measurement::Position, moved, truth, 0.0, rng));
  CHECK(f.rest[1] == 0.3);
  CHECK(worst_against_truth(puma, truth, f, rng) < 1e-10);
  // A measurement that moves a joint while another is off its rest is
  // refused by number, with the rest read from the data.
  CHECK_THROWS_WITH_AS(identify_axes(puma, [&] {
                         Observations o = simulate_observations(puma, Measurement::Position, moved, truth, 0.0, rng);
                         o.configurations(1, 0) = 0.31;  // joint 1 moves and joint 2 is off its rest
                         return o;
                       }()),
                       doctest::Contains("measurement 1 moves both q1 and q2: an axis experiment moves one joint at a time, "
                                         "the others at rest (read from the data: q1 = 0, q2 = 0.3, q3 = 0"),
                       kinsynth::InputError);
}
