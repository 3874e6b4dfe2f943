// Relative measurements (paper section 5.5): the measuring frame's unknown
// placement takes six columns of its own; what remains identifiable of the
// manipulator is what those columns cannot absorb.
#pragma once

#include <Eigen/Core>

namespace kinsynth {

struct FrameElimination {
  // The model's columns with their components in the span of the measuring
  // frame's columns removed: a combination of model parameters is invisible
  // to the rig exactly when its column lies in that span.
  Eigen::MatrixXd model_columns;
  int frame_rank = 0;       // rank of the measuring frame's columns alone
  int rank_with_frame = 0;  // rank of all columns together
  double reference_norm = 0.0;  // largest column norm before the elimination
};

// `J` holds the model's columns first and `frame_columns` measuring-frame
// columns last. The rank of the result equals rank_with_frame - frame_rank.
FrameElimination eliminate_measuring_frame(const Eigen::MatrixXd& J, Eigen::Index frame_columns);

}  // namespace kinsynth
