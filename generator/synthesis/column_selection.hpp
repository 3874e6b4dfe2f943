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
  // kept before it: the evidence for each decision.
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
inline constexpr double default_selection_tolerance = 1e-8;

ColumnSelection select_independent_columns(const Eigen::MatrixXd& J, const std::vector<int>& order,
                                           double tolerance = default_selection_tolerance,
                                           double zero_fraction = 1e-9);

}  // namespace kinsynth
