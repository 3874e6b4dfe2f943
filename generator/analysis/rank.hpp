// Numeric rank of an aggregated Jacobian, decided in a way that does not
// depend on the units of its columns (lengths and angles).
#pragma once

#include <Eigen/Core>

namespace kinsynth {

struct RankDecision {
  int rank = 0;
  Eigen::VectorXd singular_values;  // of the column-scaled matrix, descending
  Eigen::VectorXd column_scale;     // the scaling applied: J_scaled = J * diag(column_scale)
  double threshold = 0.0;           // singular values above it count
  double gap = 0.0;                 // sigma_rank / sigma_{rank+1} (infinity when full rank)
  Eigen::MatrixXd V;                // right singular vectors of the scaled matrix
};

RankDecision decide_rank(const Eigen::MatrixXd& J);

}  // namespace kinsynth
