// The one covariance of an estimate: cov(dPi) = sigma^2 (J_a^T J_a)^-1
// (paper eq. 28), computed from a triangular factor R of J_a (R^T R =
// J_a^T J_a, R = the R of a QR of J_a) by the SVD of its column-scaled form,
// so that the rank rule (rank_rule.hpp) decides on the same singular values
// as the analysis. Fixed sizes allocate nothing.
//
// The factor comes either from J_a row by row (information_factor.hpp:
// exact to working precision whatever the condition), or, without another
// pass over the measurements, from the Cholesky factor of the normal
// equations J_a^T J_a already summed by the solver. The latter is taken
// only where forming J_a^T J_a provably cannot change the verdict and
// changes the covariance by at most information_relative_tolerance (see
// covariance_from_information).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "kinsynth/runtime/jacobi_svd.hpp"
#include "kinsynth/runtime/rank_rule.hpp"
#include "kinsynth/runtime/scaled_cholesky.hpp"

namespace kinsynth::runtime {

template <int N>
struct CovarianceWorkspace {
  Eigen::Matrix<double, N, N> scaled, inverse;
  Eigen::Matrix<double, N, 1> column_scale;
  JacobiSvd<N> svd;
  ScaledCholesky<N> cholesky;
  void resize(Eigen::Index n) {
    scaled.resize(n, n);
    inverse.resize(n, n);
    column_scale.resize(n);
    svd.resize(n);
    cholesky.resize(n);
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

namespace detail {

// The rank rule and the covariance on ws.scaled = R D, the upper-triangular
// factor with its columns scaled to unit norm by D = ws.column_scale (0 for
// zero columns).
template <int N>
RankVerdict covariance_from_scaled_factor(Eigen::Index n, int zero_columns, double sigma, CovarianceWorkspace<N>& ws,
                                          Eigen::Matrix<double, N, N>& cov) {
  RankVerdict v;
  v.parameters = static_cast<int>(n);
  v.zero_columns = zero_columns;
  if constexpr (N == Eigen::Dynamic) {
    if (cov.rows() != n || cov.cols() != n) cov.resize(n, n);
  }
  if (n == 0 || !ws.svd.compute(ws.scaled)) return v;
  const auto& s = ws.svd.singular_values();
  v.rank = RankRule::rank(s, n - v.zero_columns);
  v.smallest_singular_value = s[0] > 0 ? s[n - 1] / s[0] : 0.0;
  v.condition_number = s[n - 1] > 0 ? s[0] / s[n - 1] : std::numeric_limits<double>::infinity();
  if (!v.full()) return v;
  // (J^T J)^-1 = D (G^T G)^-1 D = D G^-1 G^-T D with G = R D triangular:
  // G^-1 by back substitution (p^3 / 6 multiply-adds, as accurate as the
  // SVD's V S^-2 V^T, whose V is not needed for this).
  kernels::triangular_covariance(ws.scaled.data(), ws.column_scale.data(), n, sigma * sigma, ws.inverse.data(),
                                 cov.data());
  return v;
}

}  // namespace detail

// Decides the rank of J_a from its factor R and, at full rank, writes
// sigma^2 (J_a^T J_a)^-1 into `cov` (left unspecified otherwise).
template <int N>
RankVerdict covariance_from_factor(const Eigen::Matrix<double, N, N>& R, double sigma, CovarianceWorkspace<N>& ws,
                                   Eigen::Matrix<double, N, N>& cov) {
  const Eigen::Index n = R.cols();
  if constexpr (N == Eigen::Dynamic) {
    if (ws.column_scale.size() != n) ws.resize(n);  // sizes once
  }
  int zero_columns = 0;
  // Column norms of R equal those of J_a: Q is orthogonal.
  double largest = 0.0;
  for (Eigen::Index c = 0; c < n; ++c) {
    double squares = 0.0;
    for (Eigen::Index r = 0; r < n; ++r) squares += R(r, c) * R(r, c);
    ws.column_scale[c] = std::sqrt(squares);
    largest = std::max(largest, ws.column_scale[c]);
  }
  for (Eigen::Index c = 0; c < n; ++c) {
    if (RankRule::is_zero_column(ws.column_scale[c], largest)) {
      ws.column_scale[c] = 0.0;
      ++zero_columns;
    } else {
      ws.column_scale[c] = 1.0 / ws.column_scale[c];
    }
  }
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index r = 0; r < n; ++r) ws.scaled(r, c) = R(r, c) * ws.column_scale[c];
  return detail::covariance_from_scaled_factor<N>(n, zero_columns, sigma, ws, cov);
}

// How far the covariance from the normal equations may be from the one from
// J_a itself: 1e-4 relative (a standard deviation changes in its fifth
// digit), far below the statistical uncertainty of any covariance estimated
// from measurements (about 1 / sqrt(measurements), 3 % for 1000).
inline constexpr double information_relative_tolerance = 1e-4;

// The same verdict and covariance from the information matrix A = J_a^T
// J_a (or J_a^T W J_a) summed over `rows` scalar residuals, when that is
// as good as the factor of J_a; returns false (and writes nothing
// meaningful) otherwise, and the caller factorises J_a itself.
//
// The numeric argument. With D the unit-column scaling, the computed
// S = D A D is the exact one plus E with |E_ij| <= gamma_rows |a_i| |a_j| =
// gamma_rows (a_i the scaled columns, gamma_k = k u / (1 - k u), u = 2^-53;
// summing in any order or in blocks), and its Cholesky factor adds a
// backward error of the same form with gamma_(p+1) (scaled_cholesky.hpp).
// So ||E||_2 <= bound = p gamma_(rows + p + 1), and by Weyl's theorem each
// eigenvalue of S, sigma_k^2 of the scaled J_a, moves by at most that
// bound. Where bound <= information_relative_tolerance sigma_min^2:
//  - the rank rule's verdict is that of J_a: every sigma_k is within
//    5e-5 relative of its exact value, far inside the rule's threshold and
//    gap (1e-10, 1e4: rank_rule.hpp);
//  - (S + E)^-1 differs from S^-1 by at most bound / sigma_min^2 relative
//    (to first order), i.e. the covariance by at most the tolerance.
// Elsewhere (conditions beyond about 1e3 with 1000 positions; zero
// columns) only J_a itself decides.
template <int N>
bool covariance_from_information(const Eigen::Matrix<double, N, N>& A, double rows, double sigma,
                                 CovarianceWorkspace<N>& ws, Eigen::Matrix<double, N, N>& cov, RankVerdict& verdict) {
  const Eigen::Index n = A.cols();
  if (n == 0) return false;
  if constexpr (N == Eigen::Dynamic) {
    if (ws.column_scale.size() != n) ws.resize(n);  // sizes once
  }
  double largest = 0.0;
  for (Eigen::Index c = 0; c < n; ++c) largest = std::max(largest, A(c, c));
  for (Eigen::Index c = 0; c < n; ++c) {
    if (!std::isfinite(A(c, c)) || RankRule::is_zero_column(std::sqrt(std::max(A(c, c), 0.0)), std::sqrt(largest)))
      return false;
  }
  if (!ws.cholesky.compute(A)) return false;
  // R = L^T D^-1 with L L^T = D A D, so R D = L^T has unit columns.
  const auto& L = ws.cholesky.factor();
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index r = 0; r < n; ++r) ws.scaled(r, c) = r <= c ? L(c, r) : 0.0;
  kernels::copy(ws.cholesky.scale(), ws.column_scale);
  const RankVerdict v = detail::covariance_from_scaled_factor<N>(n, 0, sigma, ws, cov);
  const double u = std::numeric_limits<double>::epsilon() / 2;
  const double k = rows + static_cast<double>(n) + 1.0;
  const double bound = static_cast<double>(n) * k * u / (1.0 - k * u);
  const auto& s = ws.svd.singular_values();
  if (!v.full() || !(bound <= information_relative_tolerance * s[n - 1] * s[n - 1])) return false;
  verdict = v;
  return true;
}

}  // namespace kinsynth::runtime
