// The singular values of a small square matrix by one-sided (Hestenes)
// Jacobi rotations: columns are rotated in pairs until every pair is
// orthogonal to working precision; then G V = U S, and the singular values
// S are the column norms (V itself is not needed and not kept). It computes
// even the small singular values of a column-scaled factor to high relative
// accuracy (Demmel and Veselic, SIAM J. Matrix Anal. Appl. 13, 1992), which
// is what the rank rule needs, with no blocked kernels: a few loops over
// columns (dense_kernels.hpp), where Eigen's SVD module costs a second of
// compile time in every user of the runtime. Nothing is allocated.
#pragma once

#include <Eigen/Core>

#include "kinsynth/runtime/dense_kernels.hpp"

namespace kinsynth::runtime {

template <int N>
class JacobiSvd {
 public:
  // Sizes the storage for n x n; needed only when N is Dynamic.
  void resize(Eigen::Index n) {
    G_.setZero(n, n);
    work_.setZero(kernels::jacobi_work_size(n));
    descending_.setZero(n);
  }

  // False when the input is not finite (nothing then is meaningful).
  bool compute(const SquareMatrix<N>& A) {
    if constexpr (N == Eigen::Dynamic) {
      if (descending_.size() != A.cols()) resize(A.cols());  // sizes once
    }
    kernels::copy(A, G_);
    return kernels::jacobi_singular_values(G_.data(), A.cols(), work_.data(), descending_.data());
  }

  // The singular values, largest first.
  const SizedVector<N>& singular_values() const { return descending_; }

 private:
  SquareMatrix<N> G_;
  SizedVector<N> descending_;
  SizedVector<N == Eigen::Dynamic ? Eigen::Dynamic : kernels::jacobi_work_size(N)> work_;
};

}  // namespace kinsynth::runtime
