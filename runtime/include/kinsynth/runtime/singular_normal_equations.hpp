// When the normal equations J_a^T J_a cannot be solved for an undamped
// (Gauss-Newton) step. This guards the linear solve only; whether the
// parameters are identifiable is decided by the rank rule (rank_rule.hpp)
// on J_a itself, as the analysis decides it.
#pragma once

#include "kinsynth/runtime/scaled_cholesky.hpp"

namespace kinsynth::runtime {

// The smallest pivot of the Jacobi-scaled Cholesky factorisation below this
// fraction of the largest: the condition of J_a would exceed 1e6, where
// some combination of parameters is a million times less certain than the
// measurements. Semi-identifiable pairs give pivots at the rounding level,
// ~1e-16 (or no positive pivot at all). Cholesky of J_a^T J_a is
// Gram-Schmidt on the columns of J_a: pivot j is the squared distance of
// scaled column j from the span of the columns before it, so an exact
// dependency leaves the last column it involves with a pivot at the
// rounding level, and every pivot is at least the smallest eigenvalue.
inline constexpr double singular_pivot_ratio = 1e-12;

template <int N>
bool is_singular(const ScaledCholesky<N>& factorisation) {
  if (!factorisation.positive()) return true;
  return !(factorisation.smallest_pivot() > singular_pivot_ratio * factorisation.largest_pivot());
}

}  // namespace kinsynth::runtime
