#include "estimation/least_squares.hpp"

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

EstimationSummary estimate_parameters(const Model& model, Measurement m, const Observations& obs,
                                      int max_iterations, double step_tolerance) {
  EstimationSummary s;
  s.parameters = model.nominal_parameters();
  s.estimated = model.free_parameters();
  Eigen::VectorXd r = residual(model, m, obs, s.parameters);
  s.initial_cost = s.final_cost = 0.5 * r.squaredNorm();
  for (s.iterations = 0; s.iterations < max_iterations;) {
    const Eigen::MatrixXd J = stacked_jacobian(model, m, obs.configurations, s.parameters);
    const Eigen::LDLT<Eigen::MatrixXd> normal(J.transpose() * J);
    if (normal.info() != Eigen::Success || normal.vectorD().minCoeff() <= 1e-14 * normal.vectorD().maxCoeff())
      throw std::invalid_argument(
          "the estimated parameters are not identifiable from these configurations (singular normal matrix)");
    const Eigen::VectorXd step = normal.solve(J.transpose() * r);  // eq. (19)
    for (std::size_t c = 0; c < s.estimated.size(); ++c)
      s.parameters[static_cast<Eigen::Index>(s.estimated[c])] += step[static_cast<Eigen::Index>(c)];
    ++s.iterations;
    r = residual(model, m, obs, s.parameters);
    s.final_cost = 0.5 * r.squaredNorm();
    if (step.norm() <= step_tolerance * s.parameters.norm() + 1e-12) {
      s.converged = true;
      break;
    }
  }
  s.message = s.converged ? "converged: step below tolerance after " + std::to_string(s.iterations) + " iterations"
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
