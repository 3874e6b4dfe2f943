// Closed-form best fit of one point set onto another (paper eq. 9-15):
// g_i = mu R p_i + t with R a rotation, by the SVD of the centred
// cross-covariance. The tool's joint-axis identification fits a joint's
// images this way, and relative rigs fit the nominal tool points onto the
// measured ones to find the measuring frame's placement
// (measuring_frame.hpp). Nothing is allocated.
//
// Not part of runtime.hpp: it needs Eigen's SVD module, which costs its
// compile time only where a placement is registered.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/SVD>

namespace kinsynth::runtime {

struct PointRegistration {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();     // R
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();      // t
  double scale = 1.0;                                         // mu
  double rms_residual = 0.0;                                  // sqrt(F / sum w_i) at the optimum
  Eigen::Vector3d singular_values = Eigen::Vector3d::Zero();  // of S = sum w p^ g^T (eq. 15)
  // nullptr when the fit is defined; else why it is not (nothing else is then meaningful).
  const char* problem = nullptr;
};

// Minimises F = sum w_i |g_i - mu R p_i - t|^2 (eq. 10, weighted). With
// fit_scale false mu stays 1 (a rigid registration). The weights enter as
// weighted centroids and a weighted cross-covariance S = sum w_i p^ g^T,
// so the closed form stays exact; `weights` (p.cols() values) may be
// nullptr for all 1. A reflection is never returned: when V U^T is one,
// the weakest singular pair is flipped. The problem is set for point sets
// of different sizes, fewer than three points, a point that is not finite,
// a weight that is not positive and finite, or points p that do not spread
// (all equal: judged unweighted, since a point weighted down is still a
// point).
inline PointRegistration register_points(const Eigen::Ref<const Eigen::Matrix3Xd>& p,
                                         const Eigen::Ref<const Eigen::Matrix3Xd>& g, bool fit_scale,
                                         const double* weights = nullptr) {
  PointRegistration out;
  const Eigen::Index m = p.cols();
  if (g.cols() != m) {
    out.problem = "the two point sets differ in size";
    return out;
  }
  if (m < 3) {
    out.problem = "fewer than three points";
    return out;
  }
  const auto weight = [&](Eigen::Index i) { return weights ? weights[i] : 1.0; };
  double total = 0.0;
  Eigen::Vector3d p_mean = Eigen::Vector3d::Zero(), g_mean = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < m; ++i) {
    const double w = weight(i);
    if (!(std::isfinite(w) && w > 0.0)) {
      out.problem = "a weight is not positive and finite";
      return out;
    }
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(p(k, i)) || !std::isfinite(g(k, i))) {
        out.problem = "a point is not finite";
        return out;
      }
      p_mean[k] += w * p(k, i);
      g_mean[k] += w * g(k, i);
    }
    total += w;
  }
  p_mean /= total;  // weighted centroids, eq. (12)
  g_mean /= total;
  double spread = 0.0, pp = 0.0;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < m; ++i) {
    const double w = weight(i);
    const Eigen::Vector3d pc = p.col(i) - p_mean, gc = g.col(i) - g_mean;
    spread += pc.squaredNorm();
    pp += w * pc.squaredNorm();
    S.noalias() += (w * pc) * gc.transpose();
  }
  if (!(spread > 1e-24)) {
    out.problem = "the points do not spread (all equal)";
    return out;
  }
  // eq. (15): S = sum w p^ g^T = U S V^T, R = V U^T maximises trace(R S).
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  // det(V U^T) = det V det U, written out (Eigen's determinant is in its LU module).
  const auto det = [](const Eigen::Matrix3d& A) {
    return A(0, 0) * (A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1)) - A(0, 1) * (A(1, 0) * A(2, 2) - A(1, 2) * A(2, 0)) +
           A(0, 2) * (A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0));
  };
  if (det(svd.matrixV()) * det(svd.matrixU()) < 0) D(2, 2) = -1;
  out.rotation = svd.matrixV() * D * svd.matrixU().transpose();
  out.singular_values = svd.singularValues();
  if (fit_scale) {  // eq. (13)
    double gRp = 0.0;
    for (Eigen::Index i = 0; i < m; ++i)
      gRp += weight(i) * (g.col(i) - g_mean).dot(out.rotation * (p.col(i) - p_mean));
    out.scale = gRp / pp;
  }
  out.translation = g_mean - out.scale * out.rotation * p_mean;  // eq. (11)
  double squares = 0.0;
  for (Eigen::Index i = 0; i < m; ++i)
    squares += weight(i) * (g.col(i) - out.scale * out.rotation * p.col(i) - out.translation).squaredNorm();
  out.rms_residual = std::sqrt(squares / total);
  return out;
}

}  // namespace kinsynth::runtime
