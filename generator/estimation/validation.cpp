#include "estimation/validation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "error/error.hpp"
#include "estimation/calibration.hpp"
#include "kinsynth/runtime/so3.hpp"

namespace kinsynth {

ErrorStatistics error_statistics(const std::vector<double>& errors) {
  ErrorStatistics s;
  if (errors.empty()) return s;
  double sum = 0, squares = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    sum += errors[i];
    squares += errors[i] * errors[i];
    if (s.worst < 0 || errors[i] > s.max) {
      s.max = errors[i];
      s.worst = static_cast<long>(i);
    }
  }
  const auto n = static_cast<double>(errors.size());
  s.mean = sum / n;
  s.rms = std::sqrt(squares / n);
  return s;
}

double orientation_error(const Eigen::Vector3d& measured_rotation_vector, const Eigen::Matrix3d& model_rotation) {
  return runtime::so3::log(runtime::so3::exp(measured_rotation_vector) * model_rotation.transpose()).norm();
}

Observations select_observations(const Observations& obs, const std::vector<Eigen::Index>& columns) {
  Observations out;
  out.configurations.resize(obs.configurations.rows(), static_cast<Eigen::Index>(columns.size()));
  out.measured.resize(obs.measured.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k) {
    out.configurations.col(static_cast<Eigen::Index>(k)) = obs.configurations.col(columns[k]);
    out.measured.col(static_cast<Eigen::Index>(k)) = obs.measured.col(columns[k]);
  }
  if (obs.weights.size() == obs.configurations.cols()) {
    out.weights.resize(static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k) out.weights[static_cast<Eigen::Index>(k)] = obs.weights[columns[k]];
  }
  out.coordinate_scale = obs.coordinate_scale;
  for (const Eigen::Index c : columns) out.pose_numbers.push_back(pose_number(obs, c));
  if (obs.measurement_scale.size() != 0) {
    out.measurement_scale.resize(obs.measurement_scale.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k)
      out.measurement_scale.col(static_cast<Eigen::Index>(k)) = obs.measurement_scale.col(columns[k]);
  }
  return out;
}

ModelValidation validate_model(const Model& robot, MeasurementKind kind, const Observations& obs) {
  if (obs.configurations.cols() == 0) throw InputError("no measurements to validate against");
  if (!obs.configurations.allFinite() || !obs.measured.allFinite())
    throw InputError("a joint value or a measured coordinate is not finite");
  ModelValidation v;
  v.poses = static_cast<long>(obs.configurations.cols());
  v.has_orientation = observed_quantity(kind) == Measurement::Pose;
  Model predicting = robot;
  Eigen::VectorXd params = robot.nominal_parameters();
  if (is_relative(kind)) {
    // Only the placement is fitted: the robot is what is being validated.
    // With a Huber loss, as `identify --loss huber` fits (its scale from the
    // residuals' MAD): a few bad measurements among the validation data would
    // otherwise pull the placement and spread their error over every good
    // pose (3 bad points of 12 made the good ones 0.6-0.9 mm off, not 0.07).
    Model fixed = robot;
    for (Parameter& p : fixed.parameters) p.fixed = true;
    CalibrationOptions options;
    options.solver.loss.kind = runtime::LossKind::Huber;
    const CalibrationResult fit = calibrate(fixed, kind, obs, options);
    if (!fit.estimation.converged)
      throw InputError("the measuring frame's placement could not be fitted: " + fit.estimation.message);
    predicting = fit.fitted;
    params = fit.estimation.parameters;
    v.placement = placement_of(predicting, params);
  }
  // The residuals are the errors: the tool point's difference and, for
  // poses, the rotation vector of R_measured R_model^T, whose norm is
  // orientation_error.
  const Eigen::MatrixXd residuals = measurement_residuals(predicting, observed_quantity(kind), obs, params);
  const Eigen::MatrixXd weighted = weighted_residuals(obs, residuals);
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) {
    v.weighted_error.push_back(weighted.col(i).norm() / std::sqrt(static_cast<double>(weighted.rows())));
    v.pose_numbers.push_back(pose_number(obs, i));
    v.position_error.push_back(residuals.col(i).head<3>().norm());
    if (v.has_orientation) v.orientation_error.push_back(residuals.col(i).tail<3>().norm());
  }
  v.position = error_statistics(v.position_error);
  v.orientation = error_statistics(v.orientation_error);
  return v;
}

std::vector<std::size_t> validation_outliers(const ModelValidation& v, double sigma, double k) {
  std::vector<std::size_t> beyond;
  if (!(sigma > 0)) return beyond;
  for (std::size_t i = 0; i < v.weighted_error.size(); ++i)
    if (v.weighted_error[i] > k * sigma) beyond.push_back(i);
  std::sort(beyond.begin(), beyond.end(),
            [&](std::size_t a, std::size_t b) { return v.weighted_error[a] > v.weighted_error[b]; });
  return beyond;
}

}  // namespace kinsynth
