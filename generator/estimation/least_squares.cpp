#include "estimation/least_squares.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <fmt/format.h>

#include "error/error.hpp"
#include "kinsynth/runtime/covariance.hpp"
#include "kinsynth/runtime/levenberg_marquardt.hpp"
#include "kinsynth/runtime/so3.hpp"

namespace kinsynth {

long pose_number(const Observations& obs, Eigen::Index i) {
  return obs.pose_numbers.empty() ? static_cast<long>(i) + 1 : obs.pose_numbers[static_cast<std::size_t>(i)];
}

Eigen::VectorXd coordinate_weights(const Observations& obs, Eigen::Index i, Eigen::Index rows) {
  Eigen::VectorXd s = Eigen::VectorXd::Ones(rows);
  if (obs.coordinate_scale.size() == rows) s = obs.coordinate_scale;
  if (obs.weights.size() > i) s *= std::sqrt(obs.weights[i]);
  if (obs.measurement_scale.rows() == rows && obs.measurement_scale.cols() > i)
    s = s.cwiseProduct(obs.measurement_scale.col(i));
  return s;
}

bool at_rounding_level(double rms, const Observations& obs) {
  const double extent = obs.measured.size() > 0 ? std::max(1.0, obs.measured.cwiseAbs().maxCoeff()) : 1.0;
  return rms <= 1e-10 * extent;
}

double wrapped_angle(double radians) {
  const double w = std::remainder(radians, 2.0 * std::numbers::pi);
  return w <= -std::numbers::pi ? w + 2.0 * std::numbers::pi : w;
}

namespace {

// Rows of measurement i's residual (or Jacobian) scaled as the solver
// weighs them: sqrt(w_i) * coordinate_scale.
template <class Rows>
void apply_weights(const Observations& obs, Eigen::Index i, Rows&& rows) {
  if (obs.coordinate_scale.size() == 0 && obs.weights.size() == 0 && obs.measurement_scale.size() == 0) return;
  rows = coordinate_weights(obs, i, rows.rows()).asDiagonal() * rows;
}

// The solver's view of measurements of the numeric model: x holds the
// non-fixed parameters, the fixed ones stay at nominal.
class ModelProblem {
 public:
  static constexpr int parameters = Eigen::Dynamic;
  using Vector = Eigen::VectorXd;
  using Matrix = Eigen::MatrixXd;

  ModelProblem(const Model& model, Measurement m, const Observations& obs)
      : model_(model),
        kind_(m),
        obs_(obs),
        free_(model.free_parameters()),
        rows_(measurement_rows(m)),
        full_(model.nominal_parameters()),
        J_all_(rows_, static_cast<Eigen::Index>(model.parameter_count())),
        J_(rows_, static_cast<Eigen::Index>(free_.size())),
        r_(rows_) {}

  Eigen::Index parameter_count() const { return static_cast<Eigen::Index>(free_.size()); }
  long measurement_count() const { return static_cast<long>(obs_.configurations.cols()); }
  Eigen::Index residual_count() const { return obs_.configurations.cols() * rows_; }

  const char* data_problem(long* measurement) const {
    *measurement = -1;
    if (obs_.configurations.cols() != obs_.measured.cols()) return "the joint samples and the measurements differ in number";
    if (obs_.measured.rows() != rows_) return "the measurements have the wrong number of coordinates";
    if (obs_.weights.size() != 0 && obs_.weights.size() != obs_.configurations.cols())
      return "the weights and the measurements differ in number";
    if (obs_.coordinate_scale.size() != 0 && obs_.coordinate_scale.size() != rows_)
      return "the coordinate scales and the measured coordinates differ in number";
    if (obs_.coordinate_scale.size() != 0 && !(obs_.coordinate_scale.array() > 0).all())
      return "a coordinate scale is not positive";
    if (obs_.measurement_scale.size() != 0 &&
        (obs_.measurement_scale.rows() != rows_ || obs_.measurement_scale.cols() != obs_.configurations.cols()))
      return "the per-measurement scales do not match the measured coordinates";
    for (Eigen::Index i = 0; i < obs_.configurations.cols(); ++i) {
      if (!obs_.configurations.col(i).allFinite() || !obs_.measured.col(i).allFinite()) {
        *measurement = static_cast<long>(i);
        return "a joint value or a measured coordinate is not finite";
      }
      if (obs_.weights.size() != 0 && !(obs_.weights[i] > 0 && std::isfinite(obs_.weights[i]))) {
        *measurement = static_cast<long>(i);
        return "a weight is not positive and finite";
      }
      if (obs_.measurement_scale.size() != 0 &&
          !(obs_.measurement_scale.col(i).array() > 0 && obs_.measurement_scale.col(i).array().isFinite()).all()) {
        *measurement = static_cast<long>(i);
        return "a per-measurement scale (from sigma) is not positive and finite";
      }
    }
    return nullptr;
  }

  double evaluate(const Vector& x, const runtime::RobustLoss& loss, Matrix* JtJ, Vector* Jtr) {
    set(x);
    const bool with_jacobian = JtJ != nullptr && Jtr != nullptr;
    if (with_jacobian) {
      JtJ->setZero();
      Jtr->setZero();
    }
    double cost = 0.0;
    for (Eigen::Index i = 0; i < obs_.configurations.cols(); ++i) {
      residual(i);
      const runtime::LossValue value = loss(r_.squaredNorm());
      cost += value.rho;
      if (!with_jacobian) continue;
      jacobian(i);
      JtJ->selfadjointView<Eigen::Lower>().rankUpdate(J_.transpose(), value.weight);
      Jtr->noalias() += value.weight * (J_.transpose() * r_);
    }
    if (with_jacobian) *JtJ = JtJ->selfadjointView<Eigen::Lower>();
    return cost;
  }

  long first_nonfinite_measurement(const Vector& x) {
    set(x);
    for (Eigen::Index i = 0; i < obs_.configurations.cols(); ++i) {
      residual(i);
      if (!std::isfinite(r_.squaredNorm())) return static_cast<long>(i);
    }
    return -1;
  }

  double information_factor(const Vector& x, const runtime::RobustLoss& loss, Matrix& R) {
    set(x);
    Eigen::MatrixXd J = stacked_jacobian(model_, kind_, obs_.configurations, full_);
    double weighted_squares = 0.0;
    for (Eigen::Index i = 0; i < obs_.configurations.cols(); ++i) {
      residual(i);
      auto rows = J.middleRows(i * rows_, rows_);
      apply_weights(obs_, i, rows);
      const double w = loss(r_.squaredNorm()).weight;
      weighted_squares += w * r_.squaredNorm();
      J.middleRows(i * rows_, rows_) *= std::sqrt(w);
    }
    R = triangular_factor(J);
    return weighted_squares;
  }

  // An angle is kept within half a turn of its nominal value, not in
  // (-pi, pi]: a nominal Rz = -180 deg that moves by -0.03 deg stays at
  // -180.03 deg instead of jumping to +179.97 deg, so that the change from
  // nominal reads -0.03 deg.
  void normalize(Vector& x) const {
    for (std::size_t c = 0; c < free_.size(); ++c) {
      const Parameter& p = model_.parameters[free_[c]];
      if (p.motion.motion != Motion::Rotation) continue;
      double& angle = x[static_cast<Eigen::Index>(c)];
      angle = p.nominal + wrapped_angle(angle - p.nominal);
    }
  }

  const Eigen::VectorXd& full_parameters() const { return full_; }

  void set(const Vector& x) {
    for (std::size_t c = 0; c < free_.size(); ++c) full_[static_cast<Eigen::Index>(free_[c])] = x[static_cast<Eigen::Index>(c)];
  }

 private:
  void residual(Eigen::Index i) {
    r_ = measurement_residual(model_, kind_, obs_, i, full_);
    apply_weights(obs_, i, r_);
  }
  void jacobian(Eigen::Index i) {
    identification_jacobian(model_, obs_.configurations.col(i), full_, kind_, J_all_, ws_);
    for (std::size_t c = 0; c < free_.size(); ++c)
      J_.col(static_cast<Eigen::Index>(c)) = J_all_.col(static_cast<Eigen::Index>(free_[c]));
    apply_weights(obs_, i, J_);
  }

  const Model& model_;
  Measurement kind_;
  const Observations& obs_;
  std::vector<std::size_t> free_;
  Eigen::Index rows_;
  Eigen::VectorXd full_;
  Eigen::MatrixXd J_all_, J_;
  Eigen::VectorXd r_;
  KinematicsWorkspace ws_;
};

std::string rank_problem(const runtime::RankVerdict& v) {
  return fmt::format(
      "the estimated parameters are not identifiable from these configurations: rank {} of {} by the rank rule "
      "(smallest scaled singular value {:.3g} of the largest, threshold {:.0e}{})",
      v.rank, v.parameters, v.smallest_singular_value, v.threshold,
      v.zero_columns > 0 ? fmt::format("; {} parameters the measurements do not see", v.zero_columns) : "");
}

}  // namespace

Eigen::MatrixXd triangular_factor(const Eigen::MatrixXd& J) {
  const Eigen::Index p = J.cols();
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(p, p);
  if (J.rows() == 0) return R;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(J);
  const Eigen::Index k = std::min(J.rows(), p);
  R.topRows(k) = qr.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  return R;
}

Eigen::VectorXd measurement_residual(const Model& model, Measurement m, const Observations& obs, Eigen::Index i,
                                     const Eigen::VectorXd& params) {
  Eigen::VectorXd r(measurement_rows(m));
  const MeasuredPose pose = measured_pose(model, obs.configurations.col(i), params);
  r.head<3>() = obs.measured.col(i).head<3>() - pose.position;
  if (m == Measurement::Pose) {
    const Eigen::Matrix3d measured_rotation = runtime::so3::exp(obs.measured.col(i).tail<3>());
    r.tail<3>() = runtime::so3::log(measured_rotation * pose.rotation.transpose());
  }
  return r;
}

Eigen::MatrixXd measurement_residuals(const Model& model, Measurement m, const Observations& obs,
                                      const Eigen::VectorXd& params) {
  Eigen::MatrixXd r(measurement_rows(m), obs.configurations.cols());
  for (Eigen::Index i = 0; i < r.cols(); ++i) r.col(i) = measurement_residual(model, m, obs, i, params);
  return r;
}

Eigen::MatrixXd weighted_residuals(const Observations& obs, Eigen::MatrixXd residuals) {
  for (Eigen::Index i = 0; i < residuals.cols(); ++i) apply_weights(obs, i, residuals.col(i));
  return residuals;
}

Eigen::MatrixXd weighted_residuals(const Model& model, Measurement m, const Observations& obs,
                                   const Eigen::VectorXd& params) {
  return weighted_residuals(obs, measurement_residuals(model, m, obs, params));
}

Eigen::MatrixXd stacked_jacobian(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                 const Eigen::VectorXd& params) {
  const std::vector<std::size_t> free = model.free_parameters();
  const Eigen::Index rows = measurement_rows(m);
  Eigen::MatrixXd J(rows * configurations.cols(), static_cast<Eigen::Index>(free.size()));
  Eigen::MatrixXd one(rows, static_cast<Eigen::Index>(model.parameter_count()));
  KinematicsWorkspace ws;
  for (Eigen::Index i = 0; i < configurations.cols(); ++i) {
    identification_jacobian(model, configurations.col(i), params, m, one, ws);
    for (std::size_t c = 0; c < free.size(); ++c)
      J.block(rows * i, static_cast<Eigen::Index>(c), rows, 1) = one.col(static_cast<Eigen::Index>(free[c]));
  }
  return J;
}

EstimationSummary estimate_parameters(const Model& model, Measurement m, const Observations& obs,
                                      const runtime::IdentificationOptions& options, const Eigen::VectorXd* start) {
  EstimationSummary s;
  s.estimated = model.free_parameters();
  s.loss = options.loss;
  const auto p = static_cast<Eigen::Index>(s.estimated.size());
  ModelProblem problem(model, m, obs);
  runtime::SolverWorkspace<Eigen::Dynamic> ws;
  ws.resize(p);
  Eigen::VectorXd x(p);
  const Eigen::VectorXd nominal = start ? *start : model.nominal_parameters();
  for (Eigen::Index c = 0; c < p; ++c) x[c] = nominal[static_cast<Eigen::Index>(s.estimated[static_cast<std::size_t>(c)])];
  // A parameter set the configurations cannot separate is refused before
  // iterating, by the same rank rule as the analysis.
  long bad = -1;
  if (problem.data_problem(&bad) == nullptr && x.allFinite() && problem.residual_count() >= p) {
    problem.information_factor(x, runtime::RobustLoss{}, ws.R);
    runtime::CovarianceWorkspace<Eigen::Dynamic> cw;
    cw.resize(p);
    const runtime::RankVerdict start = runtime::covariance_from_factor<Eigen::Dynamic>(ws.R, 1.0, cw, ws.covariance);
    if (!start.full() && ws.R.allFinite()) throw InputError(rank_problem(start));
  }
  s.solver = runtime::solve_least_squares(problem, x, ws, options);
  problem.set(x);
  s.parameters = problem.full_parameters();
  s.converged = s.solver.converged();
  s.iterations = s.solver.iterations;
  s.initial_cost = s.solver.initial_cost;
  s.final_cost = s.solver.final_cost;
  // RMS of the plain residuals, whatever the loss: what a user compares
  // with the measuring system's accuracy.
  const auto coordinates = static_cast<double>(problem.residual_count());
  if (s.solver.reason != runtime::StopReason::InvalidInput) {
    const Eigen::MatrixXd before = measurement_residuals(model, m, obs, nominal);
    const Eigen::MatrixXd after = measurement_residuals(model, m, obs, s.parameters);
    s.rms_before = std::sqrt(before.squaredNorm() / coordinates);
    s.rms_after = std::sqrt(after.squaredNorm() / coordinates);
    s.weights.resize(after.cols());
    for (Eigen::Index i = 0; i < after.cols(); ++i) s.weights[i] = options.loss(after.col(i).squaredNorm()).weight;
  } else {
    s.rms_before = std::sqrt(s.initial_cost / coordinates);
    s.rms_after = std::sqrt(s.final_cost / coordinates);
  }
  s.residual_sigma = s.solver.residual_sigma;
  s.condition_number = s.solver.rank.condition_number;
  if (s.solver.rank.full()) s.covariance = ws.covariance;
  s.message = s.solver.message();
  return s;
}

Eigen::MatrixXd parameter_covariance(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                     double sigma) {
  const Eigen::MatrixXd J = stacked_jacobian(model, m, configurations, model.nominal_parameters());
  const Eigen::Index p = J.cols();
  runtime::CovarianceWorkspace<Eigen::Dynamic> cw;
  cw.resize(p);
  Eigen::MatrixXd cov(p, p);
  const runtime::RankVerdict v = runtime::covariance_from_factor<Eigen::Dynamic>(triangular_factor(J), sigma, cw, cov);
  if (!v.full()) throw InputError("the covariance does not exist: " + rank_problem(v));
  return cov;
}

}  // namespace kinsynth
