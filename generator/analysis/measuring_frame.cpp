#include "analysis/measuring_frame.hpp"

#include <Eigen/QR>

#include "analysis/rank.hpp"

namespace kinsynth {

FrameElimination eliminate_measuring_frame(const Eigen::MatrixXd& J, Eigen::Index frame_columns) {
  FrameElimination out;
  const Eigen::Index model_columns = J.cols() - frame_columns;
  const Eigen::MatrixXd frame = J.rightCols(frame_columns);
  out.frame_rank = decide_jacobian_rank(frame).rank;
  out.rank_with_frame = decide_jacobian_rank(J).rank;
  // An orthonormal basis of the frame columns' span: the first frame_rank
  // columns of Q in a column-pivoted QR.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(frame);
  const Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(J.rows(), out.frame_rank);
  const auto model = J.leftCols(model_columns);
  out.model_columns = model - basis * (basis.transpose() * model);
  out.reference_norm = J.colwise().norm().maxCoeff();
  return out;
}

}  // namespace kinsynth
