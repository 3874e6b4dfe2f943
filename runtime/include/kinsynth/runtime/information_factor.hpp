// The triangular factor R of the aggregated Jacobian J_a (R^T R = J_a^T J_a)
// of a generated model, built batch by batch with fixed-size Householder QR
// steps, so that the rank rule sees J_a's singular values to full precision
// (forming J_a^T J_a would square its condition) and nothing is allocated.
#pragma once

#include "kinsynth/runtime/identification_workspace.hpp"

namespace kinsynth::runtime {

template <GeneratedKinematics K>
void evaluate_information_factor(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params,
                                 IdentificationWorkspace<K>& ws, ParameterMatrix<K>& R) {
  constexpr int p = K::parameter_count;
  constexpr int m = K::measurement_size;
  R.setZero();
  int filled = 0;
  const auto fold = [&] {
    ws.stacked.template topRows<p>() = R;
    ws.stacked.template bottomRows<IdentificationWorkspace<K>::batch_rows>() = ws.J_batch;
    if (filled < ws.batch)
      ws.stacked.bottomRows(static_cast<Eigen::Index>(ws.batch - filled) * m).setZero();
    ws.qr.compute(ws.stacked);
    R = ws.qr.matrixQR().template topRows<p>().template triangularView<Eigen::Upper>();
    filled = 0;
  };
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    K::template measure<double>(q.col(i).data(), params.data(), ws.predicted.data(),
                                ws.J_batch.data() + static_cast<Eigen::Index>(filled) * m * p);
    if (++filled == ws.batch) fold();
  }
  if (filled > 0) fold();
}

}  // namespace kinsynth::runtime
