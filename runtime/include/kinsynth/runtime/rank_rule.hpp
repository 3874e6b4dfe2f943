// The one rule that decides the numeric rank of an identification Jacobian,
// shared by the analysis (kinsynth analyze), the tool's identification and
// the runtime, so that all three give the same verdict on the same data.
//
// Columns are scaled to unit Euclidean norm first, which makes the decision
// independent of units (a length column and an angle column weigh the same;
// metres or millimetres change nothing). A column whose norm is below
// zero_column_tolerance x the largest is a zero column. A singular value of
// the scaled matrix counts when it exceeds relative_threshold x the largest:
// exact dependencies leave singular values at the rounding level (about
// 1e-15 relative), genuine but weak ones stay far above.
#pragma once

#include <Eigen/Core>

namespace kinsynth::runtime {

struct RankRule {
  static constexpr double zero_column_tolerance = 1e-9;
  static constexpr double relative_threshold = 1e-10;  // threshold = relative_threshold x sigma_1
  // sigma_rank / sigma_{rank+1} below this leaves the decision in doubt.
  static constexpr double decisive_gap = 1e4;

  // The number of `singular_values` (descending, of the scaled non-zero
  // columns; the first `count` are used) above the threshold.
  template <class Vector>
  static int rank(const Vector& singular_values, Eigen::Index count) {
    if (count == 0) return 0;
    const double limit = threshold(singular_values[0]);
    int r = 0;
    while (r < count && singular_values[r] > limit) ++r;
    return r;
  }
  static double threshold(double largest_singular_value) { return relative_threshold * largest_singular_value; }
  // The zero-column test against the largest column norm.
  static bool is_zero_column(double norm, double largest_norm) {
    return !(largest_norm > 0.0 && norm > zero_column_tolerance * largest_norm);
  }
};

}  // namespace kinsynth::runtime
