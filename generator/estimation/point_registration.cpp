#include "estimation/point_registration.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

#include "error/error.hpp"

namespace kinsynth {

PointRegistration register_points(const Eigen::Matrix3Xd& p, const Eigen::Matrix3Xd& g, bool fit_scale,
                                  const Eigen::VectorXd& weights) {
  const Eigen::Index m = p.cols();
  if (g.cols() != m)
    throw InputError("point registration: " + std::to_string(g.cols()) + " points for " + std::to_string(m) +
                     " images");
  if (m < 3) throw InputError("point registration needs at least three points");
  if (!p.allFinite() || !g.allFinite()) throw InputError("point registration: a point is not finite");
  if (weights.size() != 0 && weights.size() != m)
    throw InputError("point registration: " + std::to_string(weights.size()) + " weights for " + std::to_string(m) +
                     " points");
  const Eigen::VectorXd w = weights.size() == 0 ? Eigen::VectorXd::Ones(m) : weights;
  if (!w.allFinite() || !(w.array() > 0).all())
    throw InputError("point registration: a weight is not positive and finite");
  const double total = w.sum();
  const Eigen::Vector3d p_mean = p * w / total;  // weighted centroids
  const Eigen::Vector3d g_mean = g * w / total;
  const Eigen::Matrix3Xd pc = p.colwise() - p_mean;  // eq. (12)
  const Eigen::Matrix3Xd gc = g.colwise() - g_mean;
  // Spread is judged unweighted: a point weighted down is still a point.
  if (!(pc.squaredNorm() > 1e-24)) throw InputError("point registration: the points do not spread (all equal)");
  const Eigen::Matrix3Xd wpc = pc * w.asDiagonal();
  const double pp = (wpc.cwiseProduct(pc)).sum();

  // eq. (15): S = sum w p^ g^T = U S V^T, R = V U^T maximises trace(R S).
  const Eigen::Matrix3d S = wpc * gc.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  PointRegistration out;
  out.rotation = svd.matrixV() * D * svd.matrixU().transpose();
  out.singular_values = svd.singularValues();
  out.scale = fit_scale ? (gc.cwiseProduct(out.rotation * wpc)).sum() / pp : 1.0;  // eq. (13)
  out.translation = g_mean - out.scale * out.rotation * p_mean;                 // eq. (11)
  const Eigen::Matrix3Xd residual = (g - out.scale * out.rotation * p).colwise() - out.translation;
  out.rms_residual = std::sqrt(residual.colwise().squaredNorm().dot(w) / total);
  return out;
}

}  // namespace kinsynth
