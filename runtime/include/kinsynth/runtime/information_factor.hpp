// The triangular factor R of the aggregated Jacobian J_a (R^T R = J_a^T J_a)
// of a generated model, built row by row with Givens rotations, so that the
// rank rule sees J_a's singular values to full precision (forming J_a^T J_a
// would square its condition) and nothing is allocated. Folding a row into
// R costs O(p^2), where a Householder QR of [R; batch] would refactor R
// itself for every batch; and it needs no blocked QR, whose matrix kernels
// dominated the compile time of a translation unit using the runtime.
#pragma once

#include <algorithm>

#include "kinsynth/runtime/dense_kernels.hpp"
#include "kinsynth/runtime/identification_workspace.hpp"
#include "kinsynth/runtime/measurement_batch.hpp"
#include "kinsynth/runtime/robust_loss.hpp"

namespace kinsynth::runtime {

namespace detail {

// Folds the Jacobians of the batch's first `filled` measurements into the
// upper-triangular R:
// [R; B] = Q [R'; 0] with Q a product of Givens rotations, so R'^T R' =
// R^T R + B^T B. Each rotation is taken with a scaled hypotenuse, which
// neither overflows nor underflows for any finite entries.
template <GeneratedKinematics K>
void fold_rows_into_factor(IdentificationWorkspace<K>& ws, int filled, ParameterMatrix<K>& R) {
  constexpr int p = K::parameter_count;
  for (int k = 0; k < filled; ++k) {
    for (int r = 0; r < K::measurement_size; ++r) {
      for (int i = 0; i < p; ++i) ws.factor_row[i] = ws.J_batch(k, r * p + i);
      kernels::givens_fold_row(R.data(), p, ws.factor_row.data());
    }
  }
}

// R of the Jacobian whose rows of measurement k of each batch are scaled by
// root_weight(k), called once the batch is evaluated (with its residuals,
// when `g_measured` is given).
template <GeneratedKinematics K, class RootWeight>
void fold_information_factor(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params,
                             IdentificationWorkspace<K>& ws, ParameterMatrix<K>& R,
                             const Eigen::Ref<const MeasurementSamples<K>>* g_measured, RootWeight&& root_weight) {
  std::fill(R.data(), R.data() + R.size(), 0.0);
  const auto prepared = PreparedParameters<K>::make(params.data());
  for (Eigen::Index start = 0; start < q.cols(); start += ws.batch) {
    const int filled = static_cast<int>(std::min<Eigen::Index>(ws.batch, q.cols() - start));
    measure_batch_of<K>(q, start, filled, prepared, ws, g_measured != nullptr);
    if (g_measured) batch_residuals<K>(*g_measured, start, filled, ws);
    for (int k = 0; k < filled; ++k) {
      const double root = root_weight(k);
      if (root == 1.0) continue;
      for (int e = 0; e < K::measurement_size * K::parameter_count; ++e) ws.J_batch(k, e) *= root;
    }
    fold_rows_into_factor<K>(ws, filled, R);
  }
}

}  // namespace detail

// R with R^T R = J_a^T J_a, for the covariance of a plan.
template <GeneratedKinematics K>
void evaluate_information_factor(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params,
                                 IdentificationWorkspace<K>& ws, ParameterMatrix<K>& R) {
  detail::fold_information_factor<K>(q, params, ws, R, nullptr, [](int) { return 1.0; });
}

// R with R^T R = J_a^T W J_a at the weights of `loss` on the measurements;
// returns the weighted squares sum w_i r_i^T r_i.
template <GeneratedKinematics K>
double evaluate_information_factor(const Eigen::Ref<const JointSamples<K>>& q,
                                   const Eigen::Ref<const MeasurementSamples<K>>& g_measured,
                                   const ParameterVector<K>& params, const RobustLoss& loss,
                                   IdentificationWorkspace<K>& ws, ParameterMatrix<K>& R) {
  double weighted_squares = 0.0;
  detail::fold_information_factor<K>(q, params, ws, R, &g_measured, [&](int k) {
    const double s = ws.residual_squares(k, 0);
    const double w = loss(s).weight;
    weighted_squares += w * s;
    return loss.is_squared() ? 1.0 : std::sqrt(w);
  });
  return weighted_squares;
}

}  // namespace kinsynth::runtime
