// When the normal equations J_a^T J_a cannot be solved for an undamped
// (Gauss-Newton) step. This guards the linear solve only; whether the
// parameters are identifiable is decided by the rank rule (rank_rule.hpp)
// on J_a itself, as the analysis decides it.
#pragma once

#include <Eigen/Cholesky>

namespace kinsynth::runtime {

// The smallest pivot of the pivoted LDL^T factorisation below this fraction
// of the largest: the condition of J_a would exceed 1e6, where some
// combination of parameters is a million times less certain than the
// measurements. Semi-identifiable pairs give pivots at the rounding level,
// ~1e-16. Pivoting puts the largest remaining diagonal first, so a rank
// defect shows in the last pivots.
inline constexpr double singular_pivot_ratio = 1e-12;

template <class Matrix>
bool is_singular(const Eigen::LDLT<Matrix>& factorisation) {
  if (factorisation.info() != Eigen::Success || !factorisation.isPositive()) return true;
  const auto pivots = factorisation.vectorD();
  return !(pivots.minCoeff() > singular_pivot_ratio * pivots.maxCoeff());
}

}  // namespace kinsynth::runtime
