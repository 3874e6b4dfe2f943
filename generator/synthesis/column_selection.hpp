// Greedy choice of linearly independent columns of an aggregated Jacobian
// in a given order (paper section 4.2).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace kinsynth {

struct ColumnSelection {
  std::vector<bool> kept;  // per column of the matrix
  int rank = 0;            // number of kept columns
  // Residual norm of each unit-scaled column after projecting out the columns
  // kept before it (a rejected column: all the kept ones): the evidence for
  // each decision.
  std::vector<double> residual;
  // Smallest residual among kept columns / largest among rejected ones: how
  // clearly the decisions were separated (infinity when nothing was rejected).
  double separation = 0.0;
};

// A column is scaled to unit norm (so that lengths and angles weigh alike, as
// in decide_rank) and kept when its residual after projecting out the kept
// ones exceeds `tolerance`. Exact dependencies leave residuals at the
// rounding level (about 1e-14); 1e-8 keeps a factor of about a million on
// both sides. A column whose norm is below `zero_fraction` of the largest
// column norm is a zero column (a parameter with no effect) and is never
// kept: 1e-9 for any matrix; the synthesis passes resolvable_fraction (1e-6)
// for aggregated Jacobians, the analysis's rule (decide_jacobian_rank).
//
// The order is swept at falling thresholds (selection_levels, then
// `tolerance`), each sweep over the columns not yet kept: a column that adds
// only a sliver of a new direction (residual 1e-8, as a rotation about an
// axis that CAD placed 3e-8 rad off a joint's) waits until no column in the
// order adds that direction clearly. Kept at the first sweep, it would make
// its parameter 1/residual times less certain than the one it displaced,
// though the rank is the same. Where residuals are of order one or at
// rounding level, as for the reference robots, the first sweep decides
// everything and the order alone rules.
inline constexpr double default_selection_tolerance = 1e-8;
inline constexpr double selection_levels[] = {1e-2, 1e-4, 1e-6};

ColumnSelection select_independent_columns(const Eigen::MatrixXd& J, const std::vector<int>& order,
                                           double tolerance = default_selection_tolerance,
                                           double zero_fraction = 1e-9);

}  // namespace kinsynth
