// A batch of measurements of a generated model evaluated in one call of its
// prepared batch path, into the identification workspace.
#pragma once

#include "kinsynth/runtime/identification_workspace.hpp"
#include "kinsynth/runtime/kinematics_traits.hpp"
#include "kinsynth/runtime/measurement_residual.hpp"

namespace kinsynth::runtime::detail {

// Predictions (into ws.predicted_batch, when `with_prediction`) and the
// Jacobians (into ws.J_batch) of the `count` measurements from `start` on.
// The Jacobian is always evaluated, also where only predictions are
// wanted (the search for a non-finite residual, on bad input only): one
// evaluation path of the generated code, compiled once, rather than two.
template <GeneratedKinematics K>
void measure_batch_of(const Eigen::Ref<const JointSamples<K>>& q, Eigen::Index start, int count,
                      const typename PreparedParameters<K>::type& prepared, IdentificationWorkspace<K>& ws,
                      bool with_prediction) {
  const double* joints = q.data() + start * q.outerStride();
  if (q.outerStride() != K::dof) {
    for (int k = 0; k < count; ++k)
      for (int j = 0; j < K::dof; ++j) ws.q_batch(j, k) = q(j, start + k);
    joints = ws.q_batch.data();
  }
  measure_poses<K>(count, joints, prepared, with_prediction ? ws.predicted_batch.data() : nullptr, ws.J_batch.data(),
                   ws.batch);
}

// The residuals r = measured - predicted (measurement_residual.hpp) of the
// batch's first `filled` measurements, measurement start + k as row k of
// ws.residual_batch, and their squared norms r^T r as ws.residual_squares
// entry k. Position rows are plain differences, taken a coordinate at a time
// across the batch (its values are contiguous there); orientation rows
// measurement by measurement.
template <GeneratedKinematics K>
void batch_residuals(const Eigen::Ref<const MeasurementSamples<K>>& g_measured, Eigen::Index start, int filled,
                     IdentificationWorkspace<K>& ws) {
  constexpr int m = K::measurement_size;
  if constexpr (m == 3) {
    for (int r = 0; r < m; ++r) {
      const double* measured = g_measured.data() + start * g_measured.outerStride() + r;
      for (int k = 0; k < filled; ++k)
        ws.residual_batch(k, r) = measured[k * g_measured.outerStride()] - ws.predicted_batch(k, r);
    }
  } else {
    for (int k = 0; k < filled; ++k) {
      for (int r = 0; r < m; ++r) {
        ws.measured[r] = g_measured(r, start + k);
        ws.predicted[r] = ws.predicted_batch(k, r);
      }
      measurement_residual(ws.measured, ws.predicted, ws.residual);
      for (int r = 0; r < m; ++r) ws.residual_batch(k, r) = ws.residual[r];
    }
  }
  for (int k = 0; k < filled; ++k) {
    double squares = 0.0;
    for (int r = 0; r < m; ++r) squares += ws.residual_batch(k, r) * ws.residual_batch(k, r);
    ws.residual_squares(k, 0) = squares;
  }
}

}  // namespace kinsynth::runtime::detail
