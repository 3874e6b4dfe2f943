// The runtime's dense arithmetic on small matrices (p <= ~30 parameters) as
// plain functions of the size, not templates on it: a column-major p x p
// matrix is a pointer and p. Compiled once per translation unit whatever the
// model, and with no compile-time trip counts for the compiler to unroll
// (fixed-size loops and Eigen's fixed-size decompositions cost seconds of
// compile time in every user of the runtime); at -O3 they vectorise as well
// as the fixed-size code, and the Jacobi SVD's column loops are written on
// Eigen's packets (it runs them most). The numerics are stated where each is used:
// scaled_cholesky.hpp, jacobi_svd.hpp, covariance.hpp, normal_equations.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace kinsynth::runtime {

// The normal-equation matrix and the vectors of an N-parameter problem
// (N may be Eigen::Dynamic), as the factorisations below take them.
template <int N>
using SquareMatrix = Eigen::Matrix<double, N, N>;
template <int N>
using SizedVector = Eigen::Matrix<double, N, 1>;

}  // namespace kinsynth::runtime

namespace kinsynth::runtime::kernels {

using Index = Eigen::Index;

// The SIMD vector of doubles the build targets (Eigen's packet: 2 doubles
// with SSE2 or NEON, 4 with AVX), for the kernels written with Eigen's
// packet primitives.
using Packet = Eigen::internal::packet_traits<double>::type;
inline constexpr int packet_size = Eigen::internal::packet_traits<double>::size;

// to := from for two matrices or vectors of the same type and size, entry
// by entry. A plain loop rather than Eigen's assignment (or std::swap's
// moves), whose machinery costs each user of the runtime compile time for
// every type it is instantiated with. For Eigen::Dynamic sizes both are
// sized beforehand (the workspaces' resize), as Eigen's assertions check
// in builds that keep them.
template <class Dense>
void copy(const Dense& from, Dense& to) noexcept {
  eigen_assert(from.size() == to.size());
  const double* source = from.data();
  double* target = to.data();
  for (Index k = 0; k < from.size(); ++k) target[k] = source[k];
}

// Whether all n values are finite.
inline bool all_finite(const double* v, Index n) {
  for (Index k = 0; k < n; ++k)
    if (!std::isfinite(v[k])) return false;
  return true;
}

// The upper triangle of the n x n A from its lower one.
inline void mirror_lower(double* A, Index n) {
  for (Index c = 0; c < n; ++c)
    for (Index r = 0; r < c; ++r) A[r + c * n] = A[c + r * n];
}

// L L^T = D A D, D = diag(A_ii)^-1/2, left-looking, from the lower triangle
// of A; writes D into `scale`, the pivots' range into smallest / largest.
// False when A is not positive definite to working precision.
inline bool scaled_cholesky(const double* A, Index n, double* L, double* scale, double& smallest, double& largest) {
  smallest = largest = 0.0;
  for (Index i = 0; i < n; ++i) {
    const double d = A[i + i * n];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    scale[i] = 1.0 / std::sqrt(d);
  }
  for (Index j = 0; j < n; ++j) {
    double* column = L + j * n;
    for (Index i = j; i < n; ++i) column[i] = scale[i] * A[i + j * n] * scale[j];
    // Column j minus the contributions of the columns before it; the inner
    // loop runs down a contiguous column.
    for (Index k = 0; k < j; ++k) {
      const double* previous = L + k * n;
      const double ljk = previous[j];
      for (Index i = j; i < n; ++i) column[i] -= previous[i] * ljk;
    }
    const double pivot = column[j];
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    smallest = j == 0 ? pivot : std::min(smallest, pivot);
    largest = std::max(largest, pivot);
    const double root = std::sqrt(pivot);
    column[j] = root;
    for (Index i = j + 1; i < n; ++i) column[i] /= root;
  }
  return true;
}

// b := D L^-T L^-1 D b.
inline void scaled_cholesky_solve(const double* L, const double* scale, Index n, double* b) {
  for (Index i = 0; i < n; ++i) b[i] *= scale[i];
  for (Index j = 0; j < n; ++j) {  // L y = b, by columns
    const double* column = L + j * n;
    b[j] /= column[j];
    for (Index i = j + 1; i < n; ++i) b[i] -= column[i] * b[j];
  }
  for (Index j = n - 1; j >= 0; --j) {  // L^T x = y: column j of L is row j of L^T
    const double* column = L + j * n;
    double sum = b[j];
    for (Index i = j + 1; i < n; ++i) sum -= column[i] * b[i];
    b[j] = sum / column[j];
  }
  for (Index i = 0; i < n; ++i) b[i] *= scale[i];
}

// |L^-1 e_i|^2, by forward substitution from row i on; `work` has n entries.
inline double inverse_column_squares(const double* L, Index n, Index i, double* work) {
  for (Index k = i; k < n; ++k) work[k] = 0.0;
  work[i] = 1.0;
  double squares = 0.0;
  for (Index k = i; k < n; ++k) {
    const double* column = L + k * n;
    work[k] /= column[k];
    for (Index m = k + 1; m < n; ++m) work[m] -= column[m] * work[k];
    squares += work[k] * work[k];
  }
  return squares;
}

// Scratch doubles jacobi_singular_values needs for n columns.
inline constexpr Index jacobi_work_size(Index n) { return n + 3 * (n / 2 + 1); }

namespace detail {

// a . b over n values, in two vector sums.
inline double dot(const double* a, const double* b, Index n) {
  using namespace Eigen::internal;
  Packet even = pset1<Packet>(0.0), odd = pset1<Packet>(0.0);
  Index i = 0;
  for (; i + 2 * packet_size <= n; i += 2 * packet_size) {
    even = pmadd(ploadu<Packet>(a + i), ploadu<Packet>(b + i), even);
    odd = pmadd(ploadu<Packet>(a + i + packet_size), ploadu<Packet>(b + i + packet_size), odd);
  }
  for (; i + packet_size <= n; i += packet_size) even = pmadd(ploadu<Packet>(a + i), ploadu<Packet>(b + i), even);
  double sum = predux(padd(even, odd));
  for (; i < n; ++i) sum += a[i] * b[i];
  return sum;
}

// (a, b) := (c a - s b, s a + c b) over n values.
inline void rotate(double* a, double* b, Index n, double c, double s) {
  using namespace Eigen::internal;
  const Packet vc = pset1<Packet>(c), vs = pset1<Packet>(s);
  Index i = 0;
  for (; i + packet_size <= n; i += packet_size) {
    const Packet x = ploadu<Packet>(a + i), y = ploadu<Packet>(b + i);
    pstoreu(a + i, psub(pmul(vc, x), pmul(vs, y)));
    pstoreu(b + i, padd(pmul(vs, x), pmul(vc, y)));
  }
  for (; i < n; ++i) {
    const double x = a[i], y = b[i];
    a[i] = c * x - s * y;
    b[i] = s * x + c * y;
  }
}

// Pair k of round `round` of the round-robin ("circle") ordering of m
// (even) columns: position 0 stays, the others move one place per round,
// and each round pairs every column with another, every pair once in m - 1
// rounds. Column m - 1 is a dummy when the count is odd.
inline void round_robin_pair(Index round, Index k, Index m, Index& p, Index& q) {
  const auto position = [&](Index place) {
    if (place == 0) return Index{0};
    Index moved = place - 1 + round;
    if (moved >= m - 1) moved -= m - 1;
    return 1 + moved;
  };
  p = position(k);
  q = position(m - 1 - k);
  if (p > q) std::swap(p, q);
}

}  // namespace detail

// One-sided Jacobi on the columns of G (overwritten); the singular values,
// largest first, into `values`; `work` holds jacobi_work_size(n) doubles of
// scratch. False when G is not finite.
//
// The pairs are taken a round of disjoint pairs at a time (the round-robin
// ordering), all of a round's dot products first, then all its rotations:
// in the row-cyclic order each rotation waits for the one before (they
// share a column), and the divisions and square roots between a dot product
// and its rotation set the pace. Both orders converge alike (the same sweep
// counts on the PUMA-560's factor) with the same accuracy, which is a
// property of each rotation (Demmel and Veselic); this one took half the
// time on a 25 x 25 factor.
inline bool jacobi_singular_values(double* G, Index n, double* work, double* values) {
  for (Index j = 0; j < n; ++j) values[j] = 0.0;
  double largest = 0.0;
  for (Index k = 0; k < n * n; ++k) {
    if (!std::isfinite(G[k])) return false;
    largest = std::max(largest, std::abs(G[k]));
  }
  // Scaled by a power of two (exactly) so that the largest entry is about
  // 1 when it is far from it: the products of squared norms below then
  // neither overflow nor underflow.
  int exponent = 0;
  if (largest > 0.0 && (largest > 0x1p+200 || largest < 0x1p-200)) {
    std::frexp(largest, &exponent);
    for (Index k = 0; k < n * n; ++k) G[k] = std::ldexp(G[k], -exponent);
  }
  double* squared_norms = work;
  double* gammas = work + n;
  double* cosines = gammas + (n / 2 + 1);
  double* sines = cosines + (n / 2 + 1);
  const Index m = n + (n & 1);
  // A pair counts as orthogonal when |g_p . g_q| <= n u |g_p| |g_q|: the
  // rounding level of the dot product itself; compared squared, with no
  // square root per pair (G's entries are at most about 1 here, and
  // rotations keep the sum of the squared norms).
  const double tolerance = static_cast<double>(n) * std::numeric_limits<double>::epsilon();
  const double squared_tolerance = tolerance * tolerance;
  constexpr int max_sweeps = 60;  // convergence is quadratic; ~6-10 sweeps in practice
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    bool rotated = false;
    // The squared column norms, fresh each sweep and updated by each
    // rotation in between: it keeps alpha + beta and moves t gamma from one
    // to the other.
    for (Index j = 0; j < n; ++j) squared_norms[j] = detail::dot(G + j * n, G + j * n, n);
    for (Index round = 0; round + 1 < m; ++round) {
      Index p = 0, q = 0;
      for (Index k = 0; k < m / 2; ++k) {
        detail::round_robin_pair(round, k, m, p, q);
        gammas[k] = q < n ? detail::dot(G + p * n, G + q * n, n) : 0.0;
      }
      for (Index k = 0; k < m / 2; ++k) {
        detail::round_robin_pair(round, k, m, p, q);
        sines[k] = 0.0;
        const double gamma = gammas[k];
        // Zero columns, orthogonal pairs and the dummy need no rotation.
        if (q >= n) continue;
        const double alpha = squared_norms[p], beta = squared_norms[q];
        if (!(gamma * gamma > squared_tolerance * alpha * beta)) continue;
        rotated = true;
        // The rotation that makes the pair orthogonal: t = tan(theta) the
        // smaller root of t^2 + 2 zeta t - 1 = 0, zeta = (beta - alpha) /
        // (2 gamma) (angle at most pi / 4), written with d = beta - alpha
        // as sign(d) 2 gamma / (|d| + sqrt(d^2 + 4 gamma^2)): one division
        // fewer.
        const double d = beta - alpha, twice_gamma = 2.0 * gamma;
        const double magnitude = twice_gamma / (std::abs(d) + std::sqrt(d * d + twice_gamma * twice_gamma));
        const double t = d < 0.0 ? -magnitude : magnitude;
        const double c = 1.0 / std::sqrt(1.0 + t * t);
        cosines[k] = c;
        sines[k] = c * t;
        squared_norms[p] = alpha - t * gamma;
        squared_norms[q] = beta + t * gamma;
      }
      for (Index k = 0; k < m / 2; ++k) {
        if (sines[k] == 0.0) continue;
        detail::round_robin_pair(round, k, m, p, q);
        detail::rotate(G + p * n, G + q * n, n, cosines[k], sines[k]);
      }
    }
    if (!rotated) break;
  }
  for (Index j = 0; j < n; ++j) values[j] = std::ldexp(std::sqrt(detail::dot(G + j * n, G + j * n, n)), exponent);
  // Largest first, by insertion: n is a parameter count (tens), and
  // std::sort's instantiation would cost each user of the runtime more
  // compile time than this sort takes to run.
  for (Index j = 1; j < n; ++j) {
    const double value = values[j];
    Index i = j;
    for (; i > 0 && values[i - 1] < value; --i) values[i] = values[i - 1];
    values[i] = value;
  }
  return true;
}

// cov = factor D X X^T D with X = G^-1, G upper triangular (back
// substitution, column by column); X is scratch.
inline void triangular_covariance(const double* G, const double* scale, Index n, double factor, double* X,
                                  double* cov) {
  for (Index k = 0; k < n * n; ++k) X[k] = 0.0;
  for (Index j = 0; j < n; ++j) {
    double* x = X + j * n;
    x[j] = 1.0 / G[j + j * n];
    for (Index i = j; i-- > 0;) {  // rows j - 1 down to 0
      double sum = 0.0;
      for (Index k = j; k > i; --k) sum += G[i + k * n] * x[k];
      x[i] = -sum / G[i + i * n];
    }
  }
  // (X X^T)_ik = sum over m >= max(i, k) of X_im X_km.
  for (Index k = 0; k < n; ++k) {
    for (Index i = k; i < n; ++i) {
      double sum = 0.0;
      for (Index m = i; m < n; ++m) sum += X[i + m * n] * X[k + m * n];
      cov[i + k * n] = cov[k + i * n] = factor * scale[i] * scale[k] * sum;
    }
  }
}

// Folds one row b (overwritten) into the upper-triangular R: [R; b] =
// Q [R'; 0] with Q a product of Givens rotations, so R'^T R' = R^T R +
// b^T b. Each rotation is taken with a scaled hypotenuse, which neither
// overflows nor underflows for any finite entries.
inline void givens_fold_row(double* R, Index p, double* b) {
  for (Index k = 0; k < p; ++k) {
    const double bk = b[k];
    if (bk == 0.0) continue;
    const double a = R[k + k * p];
    const double scale = std::max(std::abs(a), std::abs(bk));
    const double r = scale * std::sqrt((a / scale) * (a / scale) + (bk / scale) * (bk / scale));
    const double c = a / r, s = bk / r;
    R[k + k * p] = r;
    for (Index j = k + 1; j < p; ++j) {
      const double x = R[k + j * p], y = b[j];
      R[k + j * p] = c * x + s * y;
      b[j] = c * y - s * x;
    }
  }
}

}  // namespace kinsynth::runtime::kernels
