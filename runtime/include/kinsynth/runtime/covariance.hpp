// The one covariance of an estimate: cov(dPi) = sigma^2 (J_a^T J_a)^-1
// (paper eq. 28), computed from a triangular factor R of J_a (R^T R =
// J_a^T J_a, R = the R of a QR of J_a) by the SVD of its column-scaled form,
// so that the rank rule (rank_rule.hpp) decides on the same singular values
// as the analysis. Fixed sizes allocate nothing.
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "kinsynth/runtime/rank_rule.hpp"

namespace kinsynth::runtime {

template <int N>
struct CovarianceWorkspace {
  Eigen::Matrix<double, N, N> scaled;
  Eigen::Matrix<double, N, 1> column_scale, inverse_square;
  Eigen::JacobiSVD<Eigen::Matrix<double, N, N>, Eigen::NoQRPreconditioner> svd;
  void resize(Eigen::Index n) {
    scaled.resize(n, n);
    column_scale.resize(n);
    inverse_square.resize(n);
    svd = Eigen::JacobiSVD<Eigen::Matrix<double, N, N>, Eigen::NoQRPreconditioner>(n, n, Eigen::ComputeFullV);
  }
};

struct RankVerdict {
  int rank = 0;
  int parameters = 0;
  double smallest_singular_value = 0.0;  // of the column-scaled J_a, relative to the largest
  double condition_number = 0.0;         // largest / smallest of those singular values (inf when singular)
  double threshold = RankRule::relative_threshold;
  int zero_columns = 0;
  bool full() const { return rank == parameters; }
};

// Decides the rank of J_a from its factor R and, at full rank, writes
// sigma^2 (J_a^T J_a)^-1 into `cov` (left unspecified otherwise).
template <int N>
RankVerdict covariance_from_factor(const Eigen::Matrix<double, N, N>& R, double sigma, CovarianceWorkspace<N>& ws,
                                   Eigen::Matrix<double, N, N>& cov) {
  RankVerdict v;
  const Eigen::Index n = R.cols();
  v.parameters = static_cast<int>(n);
  // Column norms of R equal those of J_a: Q is orthogonal.
  ws.column_scale = R.colwise().norm().transpose();
  const double largest = n > 0 ? ws.column_scale.maxCoeff() : 0.0;
  for (Eigen::Index c = 0; c < n; ++c) {
    if (RankRule::is_zero_column(ws.column_scale[c], largest)) {
      ws.column_scale[c] = 0.0;
      ++v.zero_columns;
    } else {
      ws.column_scale[c] = 1.0 / ws.column_scale[c];
    }
  }
  ws.scaled.noalias() = R * ws.column_scale.asDiagonal();
  ws.svd.compute(ws.scaled, Eigen::ComputeFullV);
  const auto& s = ws.svd.singularValues();
  if (n == 0 || !s.allFinite()) return v;
  v.rank = RankRule::rank(s, n - v.zero_columns);
  v.smallest_singular_value = s[0] > 0 ? s[n - 1] / s[0] : 0.0;
  v.condition_number = s[n - 1] > 0 ? s[0] / s[n - 1] : std::numeric_limits<double>::infinity();
  if (!v.full()) return v;
  // (J^T J)^-1 = D (D J^T J D)^-1 D = D V S^-2 V^T D with D the column scale.
  ws.inverse_square = s.cwiseAbs2().cwiseInverse();
  // A coefficient-wise product: p x p once per estimate, where Eigen's
  // blocked matrix product would cost more to compile than to run.
  cov.noalias() = (ws.svd.matrixV() * ws.inverse_square.asDiagonal()).lazyProduct(ws.svd.matrixV().transpose());
  cov = ws.column_scale.asDiagonal() * cov * ws.column_scale.asDiagonal();
  cov *= sigma * sigma;
  return v;
}

}  // namespace kinsynth::runtime
