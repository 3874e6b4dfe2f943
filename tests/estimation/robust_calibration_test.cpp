// Robust estimation, per-measurement residuals and the diagnostics of a
// calibration, on a simulated UR5 measured by position: 120 poses, 25 um
// noise, and for the robust cases one measurement off by 5 mm.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/SVD>
#include <fmt/format.h>

#include "estimation/calibration.hpp"
#include "estimation/parameter_correlation.hpp"
#include "estimation/pose_residuals.hpp"
#include "estimation/robust_scale.hpp"
#include "estimation/simulation.hpp"
#include "estimation/validation.hpp"
#include "kinsynth/runtime/so3.hpp"
#include "parse/parser.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;
using runtime::LossKind;

namespace {

constexpr double noise = 25e-6;

const Model& ur5() {
  static const Model m = synthesize(load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/ur5.kin"),
                                    {MeasurementKind::Position, std::nullopt}, {})
                             .reduced;
  return m;
}

struct Campaign {
  Eigen::VectorXd truth;
  Observations fit, clean_validation;
};

Campaign campaign(std::uint64_t seed, int poses = 120) {
  std::mt19937_64 rng(seed);
  Campaign c;
  c.truth = perturbed_parameters(ur5(), 1e-3, 1e-3, rng);
  c.fit = simulate_observations(ur5(), Measurement::Position, random_configurations(ur5(), poses, rng), c.truth, noise, rng);
  c.clean_validation =
      simulate_observations(ur5(), Measurement::Position, random_configurations(ur5(), 200, rng), c.truth, noise, rng);
  return c;
}

CalibrationResult fit(const Observations& obs, LossKind loss) {
  CalibrationOptions o;
  o.solver.loss.kind = loss;
  return calibrate(ur5(), MeasurementKind::Position, obs, o);
}

double held_out_rms(const CalibrationResult& r, const Observations& validation) {
  REQUIRE(r.estimation.converged);
  return validate_model(r.calibrated, MeasurementKind::Position, validation).position.rms;
}

}  // namespace

TEST_CASE("chi-square quantiles by Wilson-Hilferty match the tables") {
  // chi2_3(0.95) = 7.8147, chi2_6(0.95) = 12.5916 (standard tables).
  CHECK(chi_square_quantile(3, 1.6448536269514722) == doctest::Approx(7.8147).epsilon(0.005));
  CHECK(chi_square_quantile(6, 1.6448536269514722) == doctest::Approx(12.5916).epsilon(0.005));
}

TEST_CASE("with a robust loss a 5 mm outlier no longer spoils the held-out error, and it is named") {
  const Campaign c = campaign(3);
  Observations spoiled = c.fit;
  const Eigen::Index outlier = 16;
  spoiled.measured(0, outlier) += 5e-3;
  const double clean = held_out_rms(fit(c.fit, LossKind::Squared), c.clean_validation);
  const double plain = held_out_rms(fit(spoiled, LossKind::Squared), c.clean_validation);
  MESSAGE(fmt::format("held-out RMS: outlier-free {:.4g} mm, plain with outlier {:.4g} mm", clean * 1e3, plain * 1e3));
  // The outlier drags every estimate: clearly worse than without it.
  CHECK(plain > 1.5 * clean);
  for (const LossKind kind : {LossKind::Huber, LossKind::Cauchy, LossKind::SoftL1}) {
    INFO(runtime::loss_name(kind));
    const CalibrationResult r = fit(spoiled, kind);
    INFO(r.estimation.message);
    const double robust = held_out_rms(r, c.clean_validation);
    MESSAGE(fmt::format("{}: held-out RMS {:.4g} mm, scale {:.4g} mm", runtime::loss_name(kind), robust * 1e3,
                        r.estimation.loss.scale * 1e3));
    CHECK(robust <= 1.1 * clean);
    CHECK(r.loss_scale_estimated);
    // The robust noise estimate is the simulated noise, not the outlier's.
    CHECK(r.estimation.residual_sigma == doctest::Approx(noise).epsilon(0.2));
    const ResidualReport report =
        residual_report(r.fitted, Measurement::Position, spoiled, r.fitted.nominal_parameters(), r.estimation, 3.0);
    REQUIRE(report.outliers.size() == 1);
    CHECK(report.outliers[0] == outlier);
    CHECK(r.estimation.weights[outlier] < 0.1);
  }
  // Even the plain fit, whose sigma the outlier inflates, names it.
  const CalibrationResult p = fit(spoiled, LossKind::Squared);
  const ResidualReport report =
      residual_report(p.fitted, Measurement::Position, spoiled, p.fitted.nominal_parameters(), p.estimation, 3.0);
  REQUIRE(report.outliers.size() == 1);
  CHECK(report.outliers[0] == outlier);
}

TEST_CASE("the robust fit is an optimum of sum rho, and its covariance is sigma^2 (J^T W J)^-1") {
  const Campaign c = campaign(8);
  Observations spoiled = c.fit;
  spoiled.measured(2, 40) -= 5e-3;
  const CalibrationResult r = fit(spoiled, LossKind::Huber);
  REQUIRE(r.estimation.converged);
  const EstimationSummary& s = r.estimation;
  // Independently: weights from the closed form of Huber's rho' at the
  // residuals, the weighted Jacobian, one Gauss-Newton step of the
  // reweighted problem by SVD (zero exactly where J^T W r, the gradient of
  // sum rho, vanishes).
  const Eigen::MatrixXd residuals = measurement_residuals(r.fitted, Measurement::Position, spoiled, s.parameters);
  Eigen::MatrixXd J = stacked_jacobian(r.fitted, Measurement::Position, spoiled.configurations, s.parameters);
  Eigen::VectorXd rw(J.rows());
  const double a = s.loss.scale;
  for (Eigen::Index i = 0; i < residuals.cols(); ++i) {
    const double norm = residuals.col(i).norm();
    const double w = norm <= a ? 1.0 : a / norm;
    J.middleRows(3 * i, 3) *= std::sqrt(w);
    rw.segment<3>(3 * i) = std::sqrt(w) * residuals.col(i);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd step = svd.solve(rw);
  const Eigen::MatrixXd inverse =
      svd.matrixV() * svd.singularValues().cwiseAbs2().cwiseInverse().asDiagonal() * svd.matrixV().transpose();
  const double sigma = s.residual_sigma;
  for (Eigen::Index k = 0; k < step.size(); ++k) {
    INFO(r.parameters[static_cast<std::size_t>(k)].name);
    CHECK(std::abs(step[k]) <= 0.1 * sigma * std::sqrt(inverse(k, k)));
    for (Eigen::Index l = 0; l < step.size(); ++l)
      CHECK(s.covariance(k, l) == doctest::Approx(sigma * sigma * inverse(k, l)).epsilon(1e-6).scale(1e-9 * s.covariance(k, k)));
  }
}

TEST_CASE("on clean data no measurement is flagged at 3 sigma") {
  // t_i^2 d is close to chi-square with d = 3: P(t_i > 3) = P(chi2_3 > 27)
  // = 6e-6, so among 120 poses a flag has probability 7e-4 per seed; the
  // bound of 18 of 20 seeds leaves room for the approximation.
  int clean_runs = 0;
  for (std::uint64_t seed = 101; seed <= 120; ++seed) {
    const Campaign c = campaign(seed);
    const CalibrationResult r = fit(c.fit, LossKind::Squared);
    REQUIRE(r.estimation.converged);
    const ResidualReport report =
        residual_report(r.fitted, Measurement::Position, c.fit, r.fitted.nominal_parameters(), r.estimation, 3.0);
    clean_runs += report.outliers.empty();
    // Standardised residuals have unit variance: the mean of t_i^2 is 1.
    double mean_square = 0;
    for (const MeasurementResidual& m : report.after) mean_square += m.standardized_rms * m.standardized_rms;
    mean_square /= static_cast<double>(report.after.size());
    CHECK(mean_square == doctest::Approx(1.0).epsilon(0.25));
  }
  MESSAGE(fmt::format("{} of 20 clean seeds without a flagged measurement", clean_runs));
  CHECK(clean_runs >= 18);
}

TEST_CASE("correlations and condition number equal an independent computation") {
  const Campaign c = campaign(21);
  const CalibrationResult r = fit(c.fit, LossKind::Squared);
  REQUIRE(r.estimation.converged);
  const EstimationSummary& s = r.estimation;
  const Eigen::MatrixXd J = stacked_jacobian(r.fitted, Measurement::Position, c.fit.configurations, s.parameters);
  const Eigen::MatrixXd inverse = (J.transpose() * J).inverse();
  const Eigen::MatrixXd rho = correlation_matrix(s.covariance);
  for (Eigen::Index k = 0; k < J.cols(); ++k)
    for (Eigen::Index l = 0; l < J.cols(); ++l)
      CHECK(rho(k, l) == doctest::Approx(inverse(k, l) / std::sqrt(inverse(k, k) * inverse(l, l))).epsilon(1e-6).scale(1e-9));
  const Eigen::MatrixXd scaled = J * J.colwise().norm().cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled);
  const Eigen::VectorXd sv = svd.singularValues();
  CHECK(s.condition_number == doctest::Approx(sv[0] / sv[sv.size() - 1]).epsilon(1e-8));
  // The listed pairs: every |rho| > 0.9, at least five, largest first.
  const std::vector<CorrelatedPair> pairs = strongest_correlations(rho);
  REQUIRE(pairs.size() >= 5);
  for (std::size_t k = 1; k < pairs.size(); ++k)
    CHECK(std::abs(pairs[k].correlation) <= std::abs(pairs[k - 1].correlation));
  long strong = 0;
  for (Eigen::Index k = 0; k < rho.rows(); ++k)
    for (Eigen::Index l = k + 1; l < rho.cols(); ++l) strong += std::abs(rho(k, l)) > 0.9;
  CHECK(pairs.size() == std::max<std::size_t>(5, static_cast<std::size_t>(strong)));
}

TEST_CASE("noise-free data: a robust loss is not fitted to rounding, and no pose is called an outlier") {
  // With zero noise the plain fit leaves residuals of ~1e-16 m; a scale
  // estimated from them would make every rounding difference look like an
  // outlier (the loss discounted 17 of 80 poses and the report named one).
  std::mt19937_64 rng(12);
  const Eigen::VectorXd truth = perturbed_parameters(ur5(), 1e-3, 1e-3, rng);
  const Observations obs =
      simulate_observations(ur5(), Measurement::Position, random_configurations(ur5(), 80, rng), truth, 0.0, rng);
  const CalibrationResult plain = fit(obs, LossKind::Squared);
  const CalibrationResult huber = fit(obs, LossKind::Huber);
  CHECK(huber.rounding_level);
  CHECK(huber.estimation.parameters == plain.estimation.parameters);
  CHECK((huber.estimation.parameters - truth).cwiseAbs().maxCoeff() < 1e-10);
  bool warned = false;
  for (const std::string& w : huber.warnings) warned = warned || w.find("rounding level") != std::string::npos;
  CHECK(warned);
  const ResidualReport report =
      residual_report(huber.fitted, Measurement::Position, obs, huber.fitted.nominal_parameters(), huber.estimation, 3.0);
  CHECK(report.rounding_level);
  CHECK(report.outliers.empty());
  // With noise the same rule stays out of the way.
  const Observations noisy =
      simulate_observations(ur5(), Measurement::Position, random_configurations(ur5(), 80, rng), truth, noise, rng);
  CHECK_FALSE(fit(noisy, LossKind::Huber).rounding_level);
}

TEST_CASE("a relative validation fits the placement robustly: bad points do not move the good poses' errors") {
  // The true UR5 measured by a tracker at an unknown place: 30 positions,
  // 3 of them off by 5 mm. The good poses' errors are the noise (their RMS
  // over 3 coordinates below 4 sigma); a least-squares placement would shift
  // by about 5 mm x 3/30 and spread that over all of them.
  std::mt19937_64 rng(61);
  Model truth = ur5();
  const Eigen::VectorXd true_parameters = perturbed_parameters(ur5(), 1e-3, 1e-3, rng);
  for (std::size_t i = 0; i < truth.parameters.size(); ++i)
    truth.parameters[i].nominal = true_parameters[static_cast<Eigen::Index>(i)];
  Observations obs = simulate_observations(truth, Measurement::Position, random_configurations(truth, 30, rng),
                                           truth.nominal_parameters(), noise, rng);
  const Eigen::Matrix3d turn(Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.1, -0.2, 1.0).normalized()));
  const Eigen::Vector3d shift(2.4, -0.7, 0.3);
  for (Eigen::Index i = 0; i < obs.measured.cols(); ++i) obs.measured.col(i) = turn * obs.measured.col(i) + shift;
  const std::vector<Eigen::Index> bad = {4, 13, 22};
  for (const Eigen::Index i : bad) obs.measured(0, i) += 5e-3;
  const ModelValidation v = validate_model(truth, MeasurementKind::RelativePosition, obs);
  for (Eigen::Index i = 0; i < obs.measured.cols(); ++i) {
    CAPTURE(i);
    const double error = v.position_error[static_cast<std::size_t>(i)];
    if (std::find(bad.begin(), bad.end(), i) != bad.end())
      CHECK(error > 4.5e-3);
    else
      CHECK(error / std::sqrt(3.0) < 4 * noise);
  }
  // A subset keeps the file's numbers of its poses.
  const Observations every_third = select_observations(obs, {0, 3, 6, 9, 12});
  const ModelValidation part = validate_model(truth, MeasurementKind::RelativePosition, every_third);
  CHECK(part.pose_numbers == std::vector<long>{1, 4, 7, 10, 13});
  CHECK(select_observations(every_third, {1, 4}).pose_numbers == std::vector<long>{4, 13});
}

TEST_CASE("a validation's likely bad poses: weighed as the fit weighs them, orientation included") {
  // The true UR5 measured as full poses, orientation weighed half as much
  // as position (coordinate_scale 0.5, as --orientation-sigma twice the
  // position's gives). Pose 3's orientation is 0.5 deg off, pose 8's
  // position 1 mm; the others carry the noise alone.
  std::mt19937_64 rng(67);
  Observations obs = simulate_observations(ur5(), Measurement::Pose, random_configurations(ur5(), 12, rng),
                                           ur5().nominal_parameters(), noise, rng);
  obs.coordinate_scale = (Eigen::VectorXd(6) << 1, 1, 1, 0.5, 0.5, 0.5).finished();
  const double turn = 0.5 * std::numbers::pi / 180;
  obs.measured.col(2).tail<3>() =
      runtime::so3::log(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                        runtime::so3::exp(obs.measured.col(2).tail<3>()));
  obs.measured(1, 7) += 1e-3;
  const ModelValidation v = validate_model(ur5(), MeasurementKind::Pose, obs);
  REQUIRE(v.weighted_error.size() == 12);
  // Pose 3: its orientation error, halved, spread over 6 coordinates; pose 8:
  // its position error over 6 (the noise's share is below 1e-4 of either).
  CHECK(v.weighted_error[2] == doctest::Approx(0.5 * turn / std::sqrt(6.0)).epsilon(0.02));
  CHECK(v.weighted_error[7] == doctest::Approx(1e-3 / std::sqrt(6.0)).epsilon(0.05));
  CHECK(validation_outliers(v, noise, 3) == std::vector<std::size_t>{2, 7});
  // Unweighted, pose 3's orientation error counts in full.
  obs.coordinate_scale.resize(0);
  const ModelValidation plain = validate_model(ur5(), MeasurementKind::Pose, obs);
  CHECK(plain.weighted_error[2] == doctest::Approx(turn / std::sqrt(6.0)).epsilon(0.02));
  CHECK(validation_outliers(plain, 0.0, 3).empty());
}

TEST_CASE("a position validation's weighted error is the error over sqrt 3 without weights") {
  std::mt19937_64 rng(71);
  const Observations obs = simulate_observations(ur5(), Measurement::Position, random_configurations(ur5(), 8, rng),
                                                 ur5().nominal_parameters(), noise, rng);
  const ModelValidation v = validate_model(ur5(), MeasurementKind::Position, obs);
  for (std::size_t i = 0; i < 8; ++i) CHECK(v.weighted_error[i] == doctest::Approx(v.position_error[i] / std::sqrt(3.0)).epsilon(1e-12));
}
