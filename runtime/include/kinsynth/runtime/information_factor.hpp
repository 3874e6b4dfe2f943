// The triangular factor R of the aggregated Jacobian J_a (R^T R = J_a^T J_a)
// of a generated model, built batch by batch with fixed-size Householder QR
// steps, so that the rank rule sees J_a's singular values to full precision
// (forming J_a^T J_a would square its condition) and nothing is allocated.
#pragma once

#include <cmath>

#include "kinsynth/runtime/identification_workspace.hpp"
#include "kinsynth/runtime/measurement_residual.hpp"
#include "kinsynth/runtime/robust_loss.hpp"

namespace kinsynth::runtime {

namespace detail {

// R of the Jacobian whose measurement i's rows are scaled by
// root_weight(i) (called after measurement i is evaluated into ws).
template <GeneratedKinematics K, class RootWeight>
void fold_information_factor(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params,
                             IdentificationWorkspace<K>& ws, ParameterMatrix<K>& R, RootWeight&& root_weight) {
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
    const double root = root_weight(i);
    if (root != 1.0) ws.J_batch.template middleRows<m>(static_cast<Eigen::Index>(filled) * m) *= root;
    if (++filled == ws.batch) fold();
  }
  if (filled > 0) fold();
}

}  // namespace detail

// R with R^T R = J_a^T J_a, for the covariance of a plan.
template <GeneratedKinematics K>
void evaluate_information_factor(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params,
                                 IdentificationWorkspace<K>& ws, ParameterMatrix<K>& R) {
  detail::fold_information_factor<K>(q, params, ws, R, [](Eigen::Index) { return 1.0; });
}

// R with R^T R = J_a^T W J_a at the weights of `loss` on the measurements;
// returns the weighted squares sum w_i r_i^T r_i.
template <GeneratedKinematics K>
double evaluate_information_factor(const Eigen::Ref<const JointSamples<K>>& q,
                                   const Eigen::Ref<const MeasurementSamples<K>>& g_measured,
                                   const ParameterVector<K>& params, const RobustLoss& loss,
                                   IdentificationWorkspace<K>& ws, ParameterMatrix<K>& R) {
  double weighted_squares = 0.0;
  detail::fold_information_factor<K>(q, params, ws, R, [&](Eigen::Index i) {
    ws.measured = g_measured.col(i);
    measurement_residual(ws.measured, ws.predicted, ws.residual);
    const double s = ws.residual.squaredNorm();
    const double w = loss(s).weight;
    weighted_squares += w * s;
    return loss.is_squared() ? 1.0 : std::sqrt(w);
  });
  return weighted_squares;
}

}  // namespace kinsynth::runtime
