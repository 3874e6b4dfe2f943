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
#include "kinsynth/runtime/identification_workspace.hpp"
#include "kinsynth/runtime/measurement_batch.hpp"
#include "kinsynth/runtime/robust_loss.hpp"

namespace kinsynth::runtime {

namespace detail {

// Adds the first `filled` measurements of the batch to J^T J (lower
// triangle) and, when Jtr is given, to J^T r. Unused rows are zeroed, so
// the update keeps its fixed size.
//
// Written as plain loops rather than Eigen's rank update: four rows of J at
// a time are added into each column of the lower triangle, so each entry
// of J^T J is loaded and stored once per four rows and the inner loop runs
// down a contiguous column (vectorised by the compiler at -O3). At p = 25
// this takes 0.75 times the time of Eigen's blocked rankUpdate per
// measurement (1.25 times at -O2, where GCC does not vectorise it), and it
// keeps Eigen's matrix-product kernels, about two seconds of compile time,
// out of every user of the runtime.
template <GeneratedKinematics K>
void fold_batch(IdentificationWorkspace<K>& ws, int filled, ParameterMatrix<K>& JtJ, ParameterVector<K>* Jtr) {
  constexpr int p = K::parameter_count;
  constexpr int rows = IdentificationWorkspace<K>::batch_rows;
  static_assert(rows % 4 == 0, "the batch is folded four rows at a time");
  const Eigen::Index used = static_cast<Eigen::Index>(filled) * K::measurement_size;
  // The unused rows are the storage's tail (row-major, or a single column).
  std::fill(ws.J_batch.data() + used * p, ws.J_batch.data() + rows * p, 0.0);
  std::fill(ws.residual_batch.data() + used, ws.residual_batch.data() + rows, 0.0);
  // Row r of the batch's Jacobian starts at J + r p, whatever the storage
  // order Eigen is told (row-major, or a single column).
  kernels::add_gram_lower(ws.J_batch.data(), rows, p, JtJ.data());
  if (Jtr) kernels::add_transposed_product(ws.J_batch.data(), ws.residual_batch.data(), rows, p, Jtr->data());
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
  constexpr int p = K::parameter_count;
  if (with_jacobian) {
    std::fill(JtJ->data(), JtJ->data() + p * p, 0.0);
    std::fill(Jtr->data(), Jtr->data() + p, 0.0);
  }
  const auto prepared = PreparedParameters<K>::make(params.data());
  double cost = 0.0, weighted = 0.0;
  for (Eigen::Index start = 0; start < q.cols(); start += ws.batch) {
    const int filled = static_cast<int>(std::min<Eigen::Index>(ws.batch, q.cols() - start));
    detail::measure_batch_of<K>(q, start, filled, prepared, ws, true);
    for (int k = 0; k < filled; ++k) {
      const double squared_norm = detail::batch_residual<K>(g_measured, start + k, k, ws);
      const LossValue value = loss(squared_norm);
      cost += value.rho;
      weighted += value.weight * squared_norm;
      if (!with_jacobian) continue;
      // Measurement k's rows: m residuals, m p Jacobian entries (row-major).
      const double root_weight = loss.is_squared() ? 1.0 : std::sqrt(value.weight);
      double* residual = ws.residual_batch.data() + k * m;
      for (int r = 0; r < m; ++r) residual[r] = root_weight * ws.residual[r];
      if (!loss.is_squared()) {
        double* rows = ws.J_batch.data() + k * m * p;
        for (int e = 0; e < m * p; ++e) rows[e] *= root_weight;
      }
    }
    if (with_jacobian) detail::fold_batch(ws, filled, *JtJ, Jtr);
  }
  if (with_jacobian) kernels::mirror_lower(JtJ->data(), p);
  if (weighted_squares) *weighted_squares = weighted;
  return cost;
}

// J_a^T J_a alone (the information matrix), for the covariance.
template <GeneratedKinematics K>
void evaluate_information_matrix(const Eigen::Ref<const JointSamples<K>>& q, const ParameterVector<K>& params,
                                 IdentificationWorkspace<K>& ws, ParameterMatrix<K>& JtJ) {
  std::fill(JtJ.data(), JtJ.data() + JtJ.size(), 0.0);
  const auto prepared = PreparedParameters<K>::make(params.data());
  for (Eigen::Index start = 0; start < q.cols(); start += ws.batch) {
    const int filled = static_cast<int>(std::min<Eigen::Index>(ws.batch, q.cols() - start));
    detail::measure_batch_of<K>(q, start, filled, prepared, ws, false);
    detail::fold_batch<K>(ws, filled, JtJ, nullptr);
  }
  kernels::mirror_lower(JtJ.data(), K::parameter_count);
}

}  // namespace kinsynth::runtime
