// Storage for an identification, sized at compile time from the generated
// model, so that iterating allocates nothing whatever the number of
// measurements: the measurements enter only through the normal equations
// J_a^T J_a and J_a^T phi_a, which are summed one measurement at a time.
#pragma once

#include <Eigen/Core>

#include "kinsynth/runtime/gram_lanes.hpp"
#include "kinsynth/runtime/kinematics_traits.hpp"
#include "kinsynth/runtime/levenberg_marquardt.hpp"

namespace kinsynth::runtime {

// A fixed-size column-major table of doubles (entry (r, c) at data()[c Rows
// + r], as in an Eigen matrix), for the workspace's batch storage, which
// only plain loops and the kernels read. Not an Eigen matrix: every distinct
// Eigen matrix type costs each user of the runtime its instantiation, and
// these sizes appear nowhere else.
template <int Rows, int Cols>
struct BatchTable {
  double values[Rows * Cols];

  double& operator()(int r, int c) { return values[c * Rows + r]; }
  double operator()(int r, int c) const { return values[c * Rows + r]; }
  double* data() { return values; }
  const double* data() const { return values; }
  static constexpr int size() { return Rows * Cols; }
};

template <GeneratedKinematics K>
struct IdentificationWorkspace {
  static constexpr int parameter_count = K::parameter_count;
  static constexpr int measurement_size = K::measurement_size;

  // Measurements are evaluated and folded into J^T J `batch` at a time: the
  // block the generated batch functions vectorise over.
  static constexpr int batch = 8;

  // One measurement.
  Eigen::Matrix<double, measurement_size, 1> measured, predicted, residual;
  // A batch of measurements: the joint values as the generated batch
  // functions read them, one column per measurement (a copy only when the
  // caller's columns are not contiguous); the predictions, residuals and
  // Jacobians element by element, as they write them with
  // support::element_major(batch): row k is measurement k, column e element
  // e (residual row r; Jacobian entry (r, i) at column r parameter_count +
  // i), so that each element's values for the batch are contiguous
  // (gram_lanes.hpp).
  BatchTable<K::dof, batch> q_batch;
  BatchTable<batch, measurement_size> predicted_batch, residual_batch;
  BatchTable<batch, 1> residual_squares;  // r^T r of each measurement's residual row
  BatchTable<batch, measurement_size * parameter_count> J_batch;
  // J^T J summed lane by lane over the batches of one evaluation.
  BatchTable<kernels::gram_lane_count<parameter_count>, 1> gram_lanes;
  // J^T r, the same way.
  BatchTable<kernels::vector_lane_count<parameter_count>, 1> gradient_lanes;

  // The solver's own storage (normal equations, steps, covariance).
  SolverWorkspace<parameter_count> solver;
  // The row of J_a being folded into the triangular factor R by Givens
  // rotations (information_factor.hpp).
  ParameterVector<K> factor_row;
};

}  // namespace kinsynth::runtime
