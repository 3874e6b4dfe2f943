#include "estimation/least_squares.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace kinsynth {
namespace {

Eigen::VectorXd residual(const Model& model, Measurement m, const Observations& obs, const Eigen::VectorXd& params) {
  const Eigen::Index rows = measurement_rows(m);
  Eigen::VectorXd r(rows * obs.configurations.cols());
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) {
    const MeasuredPose pose = measured_pose(model, obs.configurations.col(i), params);
    r.segment<3>(rows * i) = obs.measured.col(i).head<3>() - pose.position;
    if (m == Measurement::Pose) {
      const Eigen::Vector3d w = obs.measured.col(i).tail<3>();
      const Eigen::Matrix3d measured_rotation =
          w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
      const Eigen::AngleAxisd err(measured_rotation * pose.rotation.transpose());
      r.segment<3>(rows * i + 3) = err.angle() * err.axis();
    }
  }
  return r;
}

}  // namespace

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

namespace {

// The normal matrix must be definite for the estimate to be unique; its
// LDLT pivots measure that independently of the damping.
void require_identifiable(const Eigen::MatrixXd& normal) {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() <= 1e-14 * ldlt.vectorD().maxCoeff())
    throw std::invalid_argument(
        "the estimated parameters are not identifiable from these configurations (singular normal matrix)");
}

}  // namespace

EstimationSummary estimate_parameters(const Model& model, Measurement m, const Observations& obs,
                                      int max_iterations, double step_tolerance) {
  EstimationSummary s;
  s.parameters = model.nominal_parameters();
  s.estimated = model.free_parameters();
  Eigen::VectorXd r = residual(model, m, obs, s.parameters);
  s.initial_cost = s.final_cost = 0.5 * r.squaredNorm();
  Eigen::MatrixXd J = stacked_jacobian(model, m, obs.configurations, s.parameters);
  require_identifiable(J.transpose() * J);
  // Levenberg-Marquardt: Gauss-Newton steps (eq. 19) damped by lambda times
  // the diagonal of J^T J, so that a poorly conditioned model (a tool point
  // close to an axis, say) cannot throw the iterate far from the data.
  double lambda = 1e-6;
  while (s.iterations < max_iterations) {
    const Eigen::MatrixXd normal = J.transpose() * J;
    const Eigen::VectorXd gradient = J.transpose() * r;
    Eigen::MatrixXd damped = normal;
    damped.diagonal() *= 1.0 + lambda;
    const Eigen::VectorXd step = damped.ldlt().solve(gradient);
    Eigen::VectorXd trial = s.parameters;
    for (std::size_t c = 0; c < s.estimated.size(); ++c)
      trial[static_cast<Eigen::Index>(s.estimated[c])] += step[static_cast<Eigen::Index>(c)];
    const Eigen::VectorXd r_trial = residual(model, m, obs, trial);
    const double cost = 0.5 * r_trial.squaredNorm();
    ++s.iterations;
    // Converged when the step is at working precision, or when an accepted
    // step lowers the cost by less than 1e-9 of itself: with up to 1e5
    // residuals that is below 1e-3 in chi-square units, statistically
    // nothing, while a poorly conditioned direction could creep on for many
    // iterations.
    const bool small_step = step.norm() <= step_tolerance * trial.norm() + 1e-12 ||
                            (cost <= s.final_cost && s.final_cost - cost <= 1e-9 * s.final_cost);
    if (cost <= s.final_cost || small_step) {
      s.parameters = trial;
      r = r_trial;
      s.final_cost = std::min(cost, s.final_cost);
      lambda = std::max(lambda / 10, 1e-12);
      if (small_step) {
        s.converged = true;
        break;
      }
      J = stacked_jacobian(model, m, obs.configurations, s.parameters);
    } else {
      lambda *= 10;
      if (lambda > 1e12) break;  // no descent left: stationary to working precision
    }
  }
  require_identifiable(J.transpose() * J);
  s.message = s.converged ? "converged: step or relative cost change below tolerance after " + std::to_string(s.iterations) + " iterations"
              : lambda > 1e12 ? "stopped: no step lowers the cost any more (after " + std::to_string(s.iterations) + " iterations)"
                              : "stopped: iteration limit " + std::to_string(max_iterations) + " reached";
  return s;
}

Eigen::MatrixXd parameter_covariance(const Model& model, Measurement m, const Eigen::MatrixXd& configurations,
                                     double sigma) {
  const Eigen::MatrixXd J = stacked_jacobian(model, m, configurations, model.nominal_parameters());
  const Eigen::MatrixXd info = J.transpose() * J;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(info);
  if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() <= 1e-14 * ldlt.vectorD().maxCoeff())
    throw std::invalid_argument("the covariance does not exist: the parameters are not identifiable from this plan");
  return sigma * sigma * ldlt.solve(Eigen::MatrixXd::Identity(info.rows(), info.cols()));
}

}  // namespace kinsynth
