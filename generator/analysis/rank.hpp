// Numeric rank of an aggregated Jacobian, decided in a way that does not
// depend on the units of its columns (lengths and angles).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace kinsynth {

struct RankDecision {
  int rank = 0;
  Eigen::VectorXd singular_values;  // of the column-scaled matrix, descending
  Eigen::VectorXd column_scale;     // the scaling applied: J_scaled = J * diag(column_scale)
  double threshold = 0.0;           // singular values above it count
  double gap = 0.0;                 // sigma_rank / sigma_{rank+1} (infinity when full rank)
  Eigen::MatrixXd V;                // right singular vectors of the scaled matrix
  // Columns whose norm is below zero_column_tolerance x the largest column
  // norm: left out before the SVD; they come last in V (unit vectors) and
  // in singular_values (exact zeros).
  std::vector<Eigen::Index> zero_columns;
  // sigma_rank / sigma_{rank+1} below this leaves the decision in doubt.
  bool decisive() const { return gap >= decisive_gap; }
  int nonzero_columns() const { return static_cast<int>(column_scale.size()) - static_cast<int>(zero_columns.size()); }

  // For any matrix, whatever its columns' units: below 1e-9 of the largest
  // column a column is rounding residue. Aggregated Jacobians (SI units,
  // entries computed from positions of the arm's size) use the tighter
  // decide_jacobian_rank() rule.
  static constexpr double zero_column_tolerance = 1e-9;
  static constexpr double relative_threshold = 1e-10;  // threshold = relative_threshold x sigma_1
  static constexpr double decisive_gap = 1e4;
};

// Columns are scaled to unit Euclidean norm before the SVD, which makes the
// decision independent of units: a column of a length parameter and one of an
// angle parameter weigh the same, and changing metres to millimetres changes
// nothing. A singular value counts when it exceeds relative_threshold x the
// largest one; exact dependencies among columns leave singular values at the
// rounding level (about 1e-15 relative), genuine but weak ones stay far above.
RankDecision decide_rank(const Eigen::MatrixXd& J);

// The same with the zero-column test taken relative to `reference_norm`
// instead of J's largest column: for a matrix derived from a larger one (the
// model's columns with the measuring frame's span removed) whose columns may
// all have become rounding residue.
RankDecision decide_rank(const Eigen::MatrixXd& J, double reference_norm);

// The same with columns below `zero_fraction` x reference_norm left out.
RankDecision decide_rank(const Eigen::MatrixXd& J, double reference_norm, double zero_fraction);

// The rank of an aggregated Jacobian (SI units, entries computed from
// positions of the arm's size): a column below resolvable_fraction (1e-6) of
// the largest is left out as a zero column, since once scaled to unit norm its
// rounding noise would reach relative_threshold and count as rank (the
// reasoning of kinematics/resolution.hpp): such a column is below what the
// data resolve. reference_norm < 0: J's largest column.
RankDecision decide_jacobian_rank(const Eigen::MatrixXd& J, double reference_norm = -1.0);

}  // namespace kinsynth
