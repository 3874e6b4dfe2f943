// The linearised identification problem (paper eq. 2 and 19), summed
// measurement by measurement: cost F = sum rho(r_i^T r_i) (eq. 18 for the
// squared loss), J^T W J = sum w_i J_i^T J_i and J^T W r = sum w_i J_i^T r_i
// with w_i = rho'(r_i^T r_i) (robust_loss.hpp). A weighted measurement is
// folded in as sqrt(w_i) J_i and sqrt(w_i) r_i.
//
// The parameters are prepared once per evaluation and the measurements are
// evaluated a batch at a time by the generated batch path (measure_batch).
#pragma once

#include <algorithm>
#include <cmath>

#include "kinsynth/runtime/dense_kernels.hpp"
#include "kinsynth/runtime/gram_lanes.hpp"
#include "kinsynth/runtime/identification_workspace.hpp"
#include "kinsynth/runtime/measurement_batch.hpp"
#include "kinsynth/runtime/robust_loss.hpp"

namespace kinsynth::runtime {

namespace detail {

// Adds the first `filled` measurements of the batch to the lane sums of
// J^T J (ws.gram_lanes) and, `with_gradient`, of J^T r (ws.gradient_lanes).
// The unused measurements are zeroed, so that the update keeps its fixed
// size.
//
// The batch is held element by element, so that the fold runs with vectors
// across measurements (gram_lanes.hpp). Plain loops rather than Eigen's rank
// update also keep Eigen's matrix-product kernels, about two seconds of
// compile time, out of every user of the runtime.
template <GeneratedKinematics K>
void fold_batch(IdentificationWorkspace<K>& ws, int filled, bool with_gradient) {
  constexpr int p = K::parameter_count;
  constexpr int m = K::measurement_size;
  constexpr int batch = IdentificationWorkspace<K>::batch;
  // Element by element: a measurement is a row, every element a column.
  for (int k = filled; k < batch; ++k) {
    for (int e = 0; e < m * p; ++e) ws.J_batch(k, e) = 0.0;
    for (int r = 0; r < m; ++r) ws.residual_batch(k, r) = 0.0;
  }
  kernels::add_normal_equation_lanes<m, p, batch>(ws.J_batch.data(), with_gradient ? ws.residual_batch.data() : nullptr,
                                                  identification_column_rows<K>.data(), ws.gram_lanes.data(),
                                                  ws.gradient_lanes.data());
}

// J^T J (all of it) and, when Jtr is given, J^T r from the lane sums of an
// evaluation.
template <GeneratedKinematics K>
void normal_equations_from_lanes(const IdentificationWorkspace<K>& ws, ParameterMatrix<K>& JtJ,
                                 ParameterVector<K>* Jtr) {
  constexpr int p = K::parameter_count;
  std::fill(JtJ.data(), JtJ.data() + p * p, 0.0);
  kernels::add_gram_lane_sums<p>(ws.gram_lanes.data(), JtJ.data());
  kernels::mirror_lower(JtJ.data(), p);
  if (Jtr) {
    std::fill(Jtr->data(), Jtr->data() + p, 0.0);
    kernels::add_vector_lane_sums<p>(ws.gradient_lanes.data(), Jtr->data());
  }
}

}  // namespace detail

// Cost at `params`; with `JtJ` and `Jtr` non-null also the normal equations,
// and with `weighted_squares` non-null sum w_i r_i^T r_i (for the noise
// level of the covariance at these weights).
template <GeneratedKinematics K>
double evaluate_normal_equations(const Eigen::Ref<const JointSamples<K>>& q,
                                 const Eigen::Ref<const MeasurementSamples<K>>& g_measured,
                                 const ParameterVector<K>& params, const RobustLoss& loss,
                                 IdentificationWorkspace<K>& ws, ParameterMatrix<K>* JtJ, ParameterVector<K>* Jtr,
                                 double* weighted_squares = nullptr) {
  constexpr int m = K::measurement_size;
  const bool with_jacobian = JtJ != nullptr && Jtr != nullptr;
  if (with_jacobian) {
    std::fill(ws.gram_lanes.data(), ws.gram_lanes.data() + ws.gram_lanes.size(), 0.0);
    std::fill(ws.gradient_lanes.data(), ws.gradient_lanes.data() + ws.gradient_lanes.size(), 0.0);
  }
  const auto prepared = PreparedParameters<K>::make(params.data());
  double cost = 0.0, weighted = 0.0;
  for (Eigen::Index start = 0; start < q.cols(); start += ws.batch) {
    const int filled = static_cast<int>(std::min<Eigen::Index>(ws.batch, q.cols() - start));
    detail::measure_batch_of<K>(q, start, filled, prepared, ws, true);
    detail::batch_residuals<K>(g_measured, start, filled, ws);
    for (int k = 0; k < filled; ++k) {
      const double squared_norm = ws.residual_squares(k, 0);
      const LossValue value = loss(squared_norm);
      cost += value.rho;
      weighted += value.weight * squared_norm;
      if (!with_jacobian || loss.is_squared()) continue;
      // Measurement k of the batch: row k of the residuals and Jacobians.
      const double root_weight = std::sqrt(value.weight);
      for (int r = 0; r < m; ++r) ws.residual_batch(k, r) *= root_weight;
      for (int e = 0; e < m * K::parameter_count; ++e) ws.J_batch(k, e) *= root_weight;
    }
    if (with_jacobian) detail::fold_batch(ws, filled, true);
  }
  if (with_jacobian) detail::normal_equations_from_lanes(ws, *JtJ, Jtr);
  if (weighted_squares) *weighted_squares = weighted;
  return cost;
}

// J_a^T J_a alone (the information matrix), for the covariance.
template <GeneratedKinematics K>
void evaluate_information_matrix(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params,
                                 IdentificationWorkspace<K>& ws, ParameterMatrix<K>& JtJ) {
  std::fill(ws.gram_lanes.data(), ws.gram_lanes.data() + ws.gram_lanes.size(), 0.0);
  const auto prepared = PreparedParameters<K>::make(params.data());
  for (Eigen::Index start = 0; start < q.cols(); start += ws.batch) {
    const int filled = static_cast<int>(std::min<Eigen::Index>(ws.batch, q.cols() - start));
    detail::measure_batch_of<K>(q, start, filled, prepared, ws, false);
    detail::fold_batch<K>(ws, filled, false);
  }
  detail::normal_equations_from_lanes<K>(ws, JtJ, nullptr);
}

}  // namespace kinsynth::runtime
