#include "estimation/pose_residuals.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "kinsynth/runtime/covariance.hpp"

namespace kinsynth {

std::vector<MeasurementResidual> standardized_residuals(const Model& model, Measurement m, const Observations& obs,
                                                        const Eigen::VectorXd& params, const runtime::RobustLoss& loss,
                                                        double sigma) {
  const Eigen::Index d = measurement_rows(m), n = obs.configurations.cols();
  const Eigen::MatrixXd residuals = measurement_residuals(model, m, obs, params);
  Eigen::MatrixXd J = stacked_jacobian(model, m, obs.configurations, params);
  std::vector<MeasurementResidual> out(static_cast<std::size_t>(n));
  // The residuals and rows as the solver weighed them (data weights and
  // coordinate scales, then the loss's weight); the residual reported stays
  // the plain one, in metres and radians.
  Eigen::MatrixXd weighted(d, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    MeasurementResidual& r = out[static_cast<std::size_t>(i)];
    r.residual = residuals.col(i);
    r.norm = r.residual.norm();
    const Eigen::VectorXd s = coordinate_weights(obs, i, d);
    weighted.col(i) = s.cwiseProduct(r.residual);
    r.weight = loss(weighted.col(i).squaredNorm()).weight;
    J.middleRows(i * d, d) = (std::sqrt(r.weight) * s).asDiagonal() * J.middleRows(i * d, d);
  }
  // (J^T W J)^-1 by the one covariance computation, for unit sigma.
  const Eigen::Index p = J.cols();
  runtime::CovarianceWorkspace<Eigen::Dynamic> cw;
  cw.resize(p);
  Eigen::MatrixXd inverse(p, p);
  const bool full = runtime::covariance_from_factor<Eigen::Dynamic>(triangular_factor(J), 1.0, cw, inverse).full();
  for (Eigen::Index i = 0; i < n; ++i) {
    MeasurementResidual& r = out[static_cast<std::size_t>(i)];
    r.standardized.resize(d);
    for (Eigen::Index j = 0; j < d; ++j) {
      // J's rows already carry the weights: h_jj = w_i J_j A J_j^T.
      const auto row = J.row(i * d + j);
      const double h = full ? (row * inverse).dot(row) : NAN;
      r.standardized[j] = weighted(j, i) / (sigma * std::sqrt(std::max(0.0, 1.0 - h)));
    }
    r.standardized_rms = std::sqrt(r.standardized.squaredNorm() / static_cast<double>(d));
  }
  return out;
}

ResidualReport residual_report(const Model& model, Measurement m, const Observations& obs,
                               const Eigen::VectorXd& start, const EstimationSummary& fit, double outlier_k) {
  ResidualReport r;
  r.sigma = fit.residual_sigma;
  r.outlier_k = outlier_k;
  r.before = standardized_residuals(model, m, obs, start, runtime::RobustLoss{}, r.sigma);
  r.after = standardized_residuals(model, m, obs, fit.parameters, fit.loss, r.sigma);
  for (Eigen::Index i = 0; i < obs.configurations.cols(); ++i) r.pose_numbers.push_back(pose_number(obs, i));
  std::vector<long> order(r.after.size());
  std::iota(order.begin(), order.end(), 0L);
  // NaN (no leverage at a rank-deficient estimate) sorts last.
  const auto t = [&](long i) {
    const double v = r.after[static_cast<std::size_t>(i)].standardized_rms;
    return std::isfinite(v) ? v : -1.0;
  };
  std::stable_sort(order.begin(), order.end(), [&](long a, long b) { return t(a) > t(b); });
  r.rounding_level = at_rounding_level(fit.rms_after, obs);
  for (long i : order)
    if (t(i) > outlier_k && !r.rounding_level) r.outliers.push_back(i);
  for (std::size_t k = 0; k < order.size() && k < 5; ++k) r.largest.push_back(order[k]);
  return r;
}

double outlier_sigma(const ResidualReport& report) { return report.rounding_level ? 0.0 : report.sigma; }

}  // namespace kinsynth
