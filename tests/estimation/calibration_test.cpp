// Calibration with a measuring system at an unknown place (paper 5.5), and
// the property that an estimation never claims an optimum it did not reach.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/SVD>
#include <fmt/format.h>

#include "analysis/rank.hpp"
#include "error/error.hpp"
#include "estimation/calibration.hpp"
#include "estimation/simulation.hpp"
#include "estimation/validation.hpp"
#include "estimation/weight_balance.hpp"
#include "kinematics/forward.hpp"
#include "kinsynth/runtime/measurement_residual.hpp"
#include "parse/parser.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;

namespace {

Model reduced_for(const std::string& file, MeasurementKind kind) {
  Model m = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + file);
  if (!m.tool_point || m.tool_point->head<2>().norm() == 0) m.tool_point = Eigen::Vector3d(0.03, 0.02, 0.1);
  return synthesize(m, {kind, std::nullopt}, {}).reduced;
}

// A placement with a rotation of up to 180 deg about a random axis and a
// translation of up to 3 m in a random direction.
Eigen::Isometry3d random_placement(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  const Eigen::Vector3d direction = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.linear() = Eigen::AngleAxisd(std::numbers::pi * u(rng), axis).toRotationMatrix();
  M.translation() = 3.0 * u(rng) * direction;
  return M;
}

struct Recovery {
  int runs = 0, converged = 0, placements = 0;
  long within = 0, parameters = 0;
};

Recovery relative_recovery(const Model& robot, int seeds, double sigma) {
  Recovery r;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const Eigen::VectorXd truth = perturbed_parameters(robot, 1e-3, 1e-3, rng);
    BlockValues placement{};
    try {
      placement = decompose_block(random_placement(rng));
    } catch (const std::exception&) {
      continue;  // at the block's gimbal lock: not a placement the block can take
    }
    const Model rigged = with_measuring_frame(robot, placement);
    Eigen::VectorXd rigged_truth = rigged.nominal_parameters();
    rigged_truth.head(truth.size()) = truth;
    const Observations obs =
        simulate_observations(rigged, Measurement::Position, random_configurations(robot, 60, rng), rigged_truth, sigma, rng);
    ++r.runs;
    const CalibrationResult c = calibrate(robot, MeasurementKind::RelativePosition, obs);
    if (!c.estimation.converged) continue;
    ++r.converged;
    for (const ParameterEstimate& p : c.parameters) {
      if (p.placement) continue;
      const double t = truth[static_cast<Eigen::Index>(*robot.find_parameter(p.name))];
      const double error = p.motion == Motion::Rotation ? wrapped_angle(p.estimate - t) : p.estimate - t;
      ++r.parameters;
      r.within += std::abs(error) <= 3.0 * p.sigma;
    }
    const Eigen::Isometry3d found = compose_block(*c.placement), actual = compose_block(placement);
    const double angle = Eigen::AngleAxisd(found.linear() * actual.linear().transpose()).angle();
    r.placements += (found.translation() - actual.translation()).norm() < 1e-4 && angle < 1e-4;
  }
  return r;
}

}  // namespace

TEST_CASE("relative rigs at random placements: robot within 3 sigma, placement recovered (UR5 and PUMA-560)") {
  // 100 seeds per arm; 60 position measurements with 25 um noise. Under
  // the linearised model each estimate lies within 3 sigma with
  // probability 0.9973, so 95 % of all (run, parameter) pairs is a loose
  // bound that a biased estimator or a wrong sigma would still miss.
  for (const char* file : {"ur5.kin", "puma560.kin"}) {
    INFO(file);
    const Model robot = reduced_for(file, MeasurementKind::RelativePosition);
    const Recovery r = relative_recovery(robot, 100, 25e-6);
    MESSAGE(fmt::format("{}: {} runs, {} converged, {} placements recovered, {} of {} robot estimates within 3 sigma",
                        file, r.runs, r.converged, r.placements, r.within, r.parameters));
    CHECK(r.runs >= 95);
    CHECK(r.converged == r.runs);
    CHECK(r.placements == r.converged);
    CHECK(static_cast<double>(r.within) >= 0.95 * static_cast<double>(r.parameters));
  }
}

TEST_CASE("a fit that starts at its optimum converges at once") {
  const Model robot = reduced_for("ur5.kin", MeasurementKind::Position);
  std::mt19937_64 rng(5);
  const Eigen::VectorXd truth = perturbed_parameters(robot, 1e-3, 1e-3, rng);
  const Observations obs = simulate_observations(robot, Measurement::Position, random_configurations(robot, 80, rng), truth,
                                                 25e-6, rng);
  const CalibrationResult first = calibrate(robot, MeasurementKind::Position, obs);
  REQUIRE(first.estimation.converged);
  const CalibrationResult again = calibrate(first.calibrated, MeasurementKind::Position, obs);
  INFO(again.estimation.message);
  CHECK(again.estimation.converged);
  CHECK(again.estimation.iterations <= 1);
  // At the noise floor: the residual sigma is the simulated noise.
  CHECK(again.estimation.residual_sigma == doctest::Approx(25e-6).epsilon(0.2));
}

TEST_CASE("validation figures equal a direct computation") {
  const Model robot = reduced_for("ur5.kin", MeasurementKind::Pose);
  std::mt19937_64 rng(9);
  const Eigen::VectorXd truth = perturbed_parameters(robot, 1e-3, 1e-3, rng);
  const Observations obs = simulate_observations(robot, Measurement::Pose, random_configurations(robot, 25, rng), truth,
                                                 1e-4, rng);
  const ModelValidation v = validate_model(robot, MeasurementKind::Pose, obs);
  // Independently: the end frame by forward kinematics, the tool point in it.
  double sum = 0, squares = 0, worst = 0, angle_sum = 0;
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) {
    const Eigen::Isometry3d T = forward_kinematics(robot, obs.configurations.col(i), robot.nominal_parameters());
    const double e = (obs.measured.col(i).head<3>() - T * robot.tool_point_or_origin()).norm();
    sum += e;
    squares += e * e;
    worst = std::max(worst, e);
    const Eigen::Vector3d w = obs.measured.col(i).tail<3>();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    angle_sum += Eigen::AngleAxisd(R * T.linear().transpose()).angle();
  }
  const double n = static_cast<double>(obs.configurations.cols());
  CHECK(v.poses == obs.configurations.cols());
  CHECK(v.position.mean == doctest::Approx(sum / n).epsilon(1e-12));
  CHECK(v.position.rms == doctest::Approx(std::sqrt(squares / n)).epsilon(1e-12));
  CHECK(v.position.max == doctest::Approx(worst).epsilon(1e-12));
  CHECK(v.orientation.mean == doctest::Approx(angle_sum / n).epsilon(1e-9));
  CHECK(v.position.mean > 1e-4);  // the nominal model is genuinely off
}

namespace {

double cost_at(const Model& m, Measurement kind, const Observations& obs, const Eigen::VectorXd& params,
               Eigen::VectorXd* residual) {
  const Eigen::Index rows = measurement_rows(kind);
  residual->resize(rows * obs.configurations.cols());
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) {
    const MeasuredPose p = measured_pose(m, obs.configurations.col(i), params);
    residual->segment<3>(rows * i) = obs.measured.col(i).head<3>() - p.position;
  }
  return residual->squaredNorm();
}

// Independent check of an optimum: one Gauss-Newton step, solved by SVD
// on the explicitly stacked Jacobian, is within a tenth of every
// parameter's standard deviation (the loosest of the stop rule's claims;
// sigma_i = s sqrt((J^T J)^-1_ii) from the same SVD), or at working
// precision; and J_a has full rank by the analysis's decision.
bool verified_optimum(const Model& m, const Observations& obs, const EstimationSummary& s) {
  Eigen::VectorXd r;
  const double F = cost_at(m, Measurement::Position, obs, s.parameters, &r);
  if (!std::isfinite(F)) return false;
  const Eigen::MatrixXd J = stacked_jacobian(m, Measurement::Position, obs.configurations, s.parameters);
  if (decide_rank(J).rank != J.cols()) return false;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd step = svd.solve(r);
  const Eigen::MatrixXd C = svd.matrixV() * svd.singularValues().cwiseAbs2().cwiseInverse().asDiagonal() *
                            svd.matrixV().transpose();
  const double s2 = F / static_cast<double>(J.rows() - J.cols());
  for (Eigen::Index c = 0; c < step.size(); ++c) {
    const double x = s.parameters[static_cast<Eigen::Index>(s.estimated[static_cast<std::size_t>(c)])];
    if (std::abs(step[c]) > std::max(0.1 * std::sqrt(s2 * C(c, c)), 1e-12 * (std::abs(x) + 1.0))) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("estimation never claims what it did not reach") {
  // Random 3-joint arms (DH with random lengths and twists), reduced for
  // position measurements; then random data of four kinds: sound, with a
  // non-finite or overflowing value, from a rank-deficient parameter set,
  // and from a wildly wrong start. "Converged" must come with a finite cost
  // at an independently verified optimum of full rank; anything else must
  // say whether the data or the (starting) model is at fault.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> length(0.05, 0.5), twist(-3.0, 3.0), start(-1.5, 1.5);
  int claimed = 0, refused = 0;
  for (int arm = 0; arm < 12; ++arm) {
    std::string text = "robot random\ndh standard\n";
    for (int j = 1; j <= 3; ++j)
      text += fmt::format("q{} R {} {} {} 0\n", j, length(rng), twist(rng), length(rng));
    text += "end\ntool 0.05 0.03 0.08\n";
    const Model nominal = parse_model(text);
    Model reduced;
    try {
      SynthesisOptions o;
      o.method = SynthesisMethod::Columns;
      reduced = synthesize(nominal, {MeasurementKind::Position, std::nullopt}, o).reduced;
    } catch (const std::exception&) {
      continue;
    }
    for (int kind = 0; kind < 4; ++kind) {
      CAPTURE(arm);
      CAPTURE(kind);
      Model m = reduced;
      const Eigen::VectorXd truth = perturbed_parameters(m, 2e-3, 2e-3, rng);
      Observations obs = simulate_observations(m, Measurement::Position, random_configurations(m, 30, rng), truth, 1e-5, rng);
      if (kind == 1) obs.measured(1, 7) = (arm % 2 == 0) ? 1e308 : std::nan("");
      if (kind == 2)
        for (Parameter& p : m.parameters) p.fixed = false;  // the complete DH set: redundant
      if (kind == 3)
        for (std::size_t i : m.free_parameters()) m.parameters[i].nominal += start(rng);
      EstimationSummary s;
      try {
        s = estimate_parameters(m, Measurement::Position, obs);
      } catch (const kinsynth::InputError& e) {
        CHECK(std::string(e.what()).find("not identifiable") != std::string::npos);
        ++refused;
        continue;
      }
      INFO(s.message);
      if (s.converged) {
        ++claimed;
        CHECK(std::isfinite(s.final_cost));
        CHECK(verified_optimum(m, obs, s));
        CHECK(kind != 1);
      } else {
        ++refused;
        CHECK(s.solver.fault() != runtime::Fault::None);
        const bool says = s.message.find("data") != std::string::npos || s.message.find("model") != std::string::npos;
        CHECK(says);
      }
    }
  }
  // The property was exercised both ways.
  MESSAGE(fmt::format("{} estimations claimed convergence (all verified), {} refused", claimed, refused));
  CHECK(claimed > 5);
  CHECK(refused > 5);
}

TEST_CASE("a file in millimetres read as metres is warned about") {
  const Model robot = reduced_for("ur5.kin", MeasurementKind::Position);
  std::mt19937_64 rng(12);
  Observations obs = simulate_observations(robot, Measurement::Position, random_configurations(robot, 40, rng),
                                           robot.nominal_parameters(), 25e-6, rng);
  const CalibrationResult right = calibrate(robot, MeasurementKind::Position, obs);
  for (const std::string& w : right.warnings) CHECK(w.find("units") == std::string::npos);
  obs.measured *= 1000.0;  // the numbers of a millimetre file, taken as metres
  const CalibrationResult wrong = calibrate(robot, MeasurementKind::Position, obs);
  bool warned = false;
  for (const std::string& w : wrong.warnings) warned = warned || w.find("units may be wrong") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("joint values in degrees read as radians are warned about") {
  // Random configurations within the UR5's limits (at most a half turn);
  // the same numbers in degrees reach tens of radians.
  const Model robot = reduced_for("ur5.kin", MeasurementKind::Position);
  std::mt19937_64 rng(13);
  Observations obs = simulate_observations(robot, Measurement::Position, random_configurations(robot, 40, rng),
                                           robot.nominal_parameters(), 25e-6, rng);
  CHECK(obs.configurations.cwiseAbs().maxCoeff() <= 3.14159265358979323846 + 1e-12);
  const CalibrationResult right = calibrate(robot, MeasurementKind::Position, obs);
  for (const std::string& w : right.warnings) CHECK(w.find("degrees read as radians") == std::string::npos);
  obs.configurations *= 180.0 / 3.14159265358979323846;
  const CalibrationResult wrong = calibrate(robot, MeasurementKind::Position, obs);
  bool warned = false;
  for (const std::string& w : wrong.warnings) warned = warned || w.find("were degrees read as radians?") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("pose data weighed unlike its noise is reported, with the noise each kind shows") {
  // The simulation puts the same noise on every coordinate, metres and
  // radians alike, so 1 m against 1 rad weighs it right; an orientation
  // sigma declared four times the position sigma weighs the orientation
  // residuals by 1/4, which their spread must then show.
  const Model robot = reduced_for("ur5.kin", MeasurementKind::Pose);
  std::mt19937_64 rng(13);
  const Eigen::VectorXd truth = perturbed_parameters(robot, 1e-3, 1e-3, rng);
  constexpr double sigma = 1e-4;
  Observations obs =
      simulate_observations(robot, Measurement::Pose, random_configurations(robot, 200, rng), truth, sigma, rng);
  const auto mentions_weights = [](const CalibrationResult& r) {
    for (const std::string& w : r.warnings)
      if (w.find("after weighting") != std::string::npos) return true;
    return false;
  };
  const CalibrationResult balanced = calibrate(robot, MeasurementKind::Pose, obs);
  REQUIRE(balanced.estimation.converged);
  CHECK_FALSE(mentions_weights(balanced));

  obs.coordinate_scale = (Eigen::VectorXd(6) << 1, 1, 1, 0.25, 0.25, 0.25).finished();
  const CalibrationResult skewed = calibrate(robot, MeasurementKind::Pose, obs);
  REQUIRE(skewed.estimation.converged);
  CHECK(mentions_weights(skewed));
  const Eigen::VectorXd& x = skewed.estimation.parameters;
  const std::optional<WeightBalance> b =
      weight_balance(measurement_residuals(skewed.fitted, Measurement::Pose, obs, x),
                     weighted_residuals(skewed.fitted, Measurement::Pose, obs, x),
                     static_cast<Eigen::Index>(skewed.estimation.estimated.size()));
  REQUIRE(b);
  // 600 coordinates of each kind, so each spread's sampling error is about
  // 4 %; the fit, leaning on the over-weighted positions, absorbs part of
  // their noise (over seeds 13 to 89 the position spread read 0.87-1.00 of
  // the noise, the orientation spread 0.98-1.03, the ratio 0.25-0.28).
  CHECK(b->ratio == doctest::Approx(0.25).epsilon(0.2));
  CHECK(b->position_sigma == doctest::Approx(sigma).epsilon(0.2));
  CHECK(b->orientation_sigma == doctest::Approx(sigma).epsilon(0.1));

  // Too few measurements to read the spreads from: 6 m - p < 3 m.
  const Eigen::MatrixXd few = Eigen::MatrixXd::Random(6, 4);
  CHECK_FALSE(weight_balance(few, few, 20));
  CHECK(weight_balance(few, few, 12));
}
