// Storage for an identification, sized at compile time from the generated
// model, so that iterating allocates nothing whatever the number of
// measurements: the measurements enter only through the normal equations
// J_a^T J_a and J_a^T phi_a, which are summed one measurement at a time.
#pragma once

#include <Eigen/Core>

#include "kinsynth/runtime/kinematics_traits.hpp"
#include "kinsynth/runtime/levenberg_marquardt.hpp"

namespace kinsynth::runtime {

template <GeneratedKinematics K>
struct IdentificationWorkspace {
  static constexpr int parameter_count = K::parameter_count;
  static constexpr int measurement_size = K::measurement_size;
  // The generated code writes its Jacobian row-major; a single column is
  // stored the same either way, and Eigen only accepts it column-major.
  static constexpr int jacobian_storage = parameter_count == 1 ? Eigen::ColMajor : Eigen::RowMajor;

  // Measurements are evaluated and folded into J^T J `batch` at a time
  // (normal_equations.hpp, four rows of J per pass over J^T J): the block
  // the generated batch functions vectorise over.
  static constexpr int batch = 8;
  static constexpr int batch_rows = batch * measurement_size;

  // One measurement.
  Eigen::Matrix<double, measurement_size, 1> measured, predicted, residual;
  // A batch of measurements as the generated batch functions read and write
  // them: joint values (a copy only when the caller's columns are not
  // contiguous) and predictions, one column per measurement.
  Eigen::Matrix<double, K::dof, batch> q_batch;
  Eigen::Matrix<double, measurement_size, batch> predicted_batch;
  // The Jacobians and residuals of a batch, stacked; measurement k writes
  // rows k * measurement_size onwards.
  Eigen::Matrix<double, batch_rows, parameter_count, jacobian_storage> J_batch;
  Eigen::Matrix<double, batch_rows, 1> residual_batch;

  // The solver's own storage (normal equations, steps, covariance).
  SolverWorkspace<parameter_count> solver;
  // The row of J_a being folded into the triangular factor R by Givens
  // rotations (information_factor.hpp).
  ParameterVector<K> factor_row;
};

}  // namespace kinsynth::runtime
