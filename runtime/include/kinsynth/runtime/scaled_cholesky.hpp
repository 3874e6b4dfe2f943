// The Cholesky factorisation of the normal equations in Jacobi-scaled form,
// S = D A D = L L^T with D = diag(A_ii)^-1/2, as Ceres scales its Jacobian
// columns: S has a unit diagonal whatever the parameters' units, which
// keeps the pivots comparable (a metre column and a radian column weigh the
// same) and bounds every entry of S by 1. Cholesky of a symmetric positive
// definite matrix needs no pivoting to be backward stable: the computed L
// is the exact factor of S + E with |E| <= (n + 1) u |L| |L^T| (Higham,
// Accuracy and Stability, thm. 10.3), and with a unit diagonal
// |L| |L^T| <= 1 entrywise, so E is at rounding level relative to S.
//
// Written out as plain loops (dense_kernels.hpp): p^3 / 6 multiply-adds
// for the p <= ~30 parameters of an identification, where Eigen's blocked
// LDLT kernels cost seconds of compile time in every user of the runtime
// and run no faster at this size. Nothing is allocated.
#pragma once

#include <Eigen/Core>

#include "kinsynth/runtime/dense_kernels.hpp"

namespace kinsynth::runtime {

template <int N>
class ScaledCholesky {
 public:
  // Factorises the symmetric A (its lower triangle is read). False when A
  // is not positive definite to working precision: a diagonal entry that is
  // not positive and finite, or a pivot that is not.
  bool compute(const SquareMatrix<N>& A) {
    if constexpr (N == Eigen::Dynamic) {
      if (scale_.size() != A.rows()) resize(A.rows());  // sizes once
    }
    positive_ = kernels::scaled_cholesky(A.data(), A.rows(), L_.data(), scale_.data(), smallest_pivot_, largest_pivot_);
    return positive_;
  }

  // Sizes the storage for n parameters; needed only when N is Dynamic.
  void resize(Eigen::Index n) {
    L_.setZero(n, n);
    scale_.setZero(n);
  }

  // b := A^-1 b = D L^-T L^-1 D b. Only after a successful compute.
  void solve_in_place(SizedVector<N>& b) const {
    kernels::scaled_cholesky_solve(L_.data(), scale_.data(), b.size(), b.data());
  }

  // (A^-1)_ii = D_i^2 (S^-1)_ii = D_i^2 |L^-1 e_i|^2: one forward
  // substitution from row i on ((n - i)^2 / 2 multiply-adds), `work` its
  // scratch. Only after a successful compute.
  double inverse_diagonal(Eigen::Index i, SizedVector<N>& work) const {
    return scale_[i] * scale_[i] * kernels::inverse_column_squares(L_.data(), scale_.size(), i, work.data());
  }

  bool positive() const { return positive_; }
  // The pivots d_j = L_jj^2 of the scaled matrix (each in (0, 1]).
  double smallest_pivot() const { return smallest_pivot_; }
  double largest_pivot() const { return largest_pivot_; }
  // L (lower triangle; the strict upper triangle is unspecified) and D.
  const SquareMatrix<N>& factor() const { return L_; }
  const SizedVector<N>& scale() const { return scale_; }

 private:
  SquareMatrix<N> L_;
  SizedVector<N> scale_;
  double smallest_pivot_ = 0.0, largest_pivot_ = 0.0;
  bool positive_ = false;
};

}  // namespace kinsynth::runtime
