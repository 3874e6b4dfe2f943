// What runtime/ needs from a generated model: the `Kinematics` struct of a
// header written by `kinsynth generate`, or any type with the same members.
#pragma once

// The runtime states its requirement where a consumer meets it first: it is
// written with concepts (C++20). The generated headers alone need only C++17.
#if defined(_MSVC_LANG) ? _MSVC_LANG < 202002L : __cplusplus < 202002L
#error "kinsynth runtime needs C++20 (compile with -std=c++20); the generated model headers alone need C++17"
#endif

#include <array>
#include <concepts>

#include <Eigen/Core>

#include "kinsynth/generated_support.hpp"

namespace kinsynth::runtime {

// K::measure(q, params, g, J_g_params) writes the measurement g
// (measurement_size) and its Jacobian (measurement_size x parameter_count,
// row-major) at joint values q (dof) and parameters params.
template <class K>
concept GeneratedKinematics =
    requires(const double* q, const double* params, double* g, double* J) {
      { K::dof } -> std::convertible_to<int>;
      { K::parameter_count } -> std::convertible_to<int>;
      { K::measurement_size } -> std::convertible_to<int>;
      K::template measure<double>(q, params, g, J);
    } && (K::measurement_size == 3 || K::measurement_size == 6) && K::dof > 0 && K::parameter_count > 0;

// A generated header's prepared, batched path: prepare(params) once per
// parameter vector, then measure_batch(count, q, prepared, g, J_g_params,
// layout) for `count` poses stored one after the other (q: count x dof),
// the outputs laid out element by element (support::BatchLayout).
template <class K>
concept PreparedBatchKinematics =
    GeneratedKinematics<K> && requires(int count, const double* q, const double* params, double* g, double* J) {
      K::template prepare<double>(params);
      K::template measure_batch<double>(count, q, K::template prepare<double>(params), g, J,
                                        support::element_major(count));
    };

// What the runtime evaluates a parameter vector through: the generated
// Prepared<double> where the model has one, else the parameters themselves
// (a hand-written model with only `measure`).
template <GeneratedKinematics K>
struct PreparedParameters {
  using type = const double*;
  static type make(const double* params) noexcept { return params; }
};
template <PreparedBatchKinematics K>
struct PreparedParameters<K> {
  using type = typename K::template Prepared<double>;
  static type make(const double* params) noexcept { return K::template prepare<double>(params); }
};

// g and J_g_params (either may be nullptr) of `count` consecutive poses,
// element by element: element e of pose k at [e * leading + k], leading >=
// count. Through measure_batch where the model has it, else pose by pose.
template <GeneratedKinematics K>
void measure_poses(int count, const double* q, const typename PreparedParameters<K>::type& prepared, double* g,
                   double* J_g_params, int leading) noexcept {
  if constexpr (PreparedBatchKinematics<K>) {
    K::template measure_batch<double>(count, q, prepared, g, J_g_params, support::element_major(leading));
  } else {
    constexpr int m = K::measurement_size;
    constexpr int jacobian_size = K::measurement_size * K::parameter_count;
    double g_pose[m], J_pose[jacobian_size];
    for (int k = 0; k < count; ++k) {
      K::template measure<double>(q + k * K::dof, prepared, g != nullptr ? g_pose : nullptr,
                                  J_g_params != nullptr ? J_pose : nullptr);
      if (g != nullptr)
        for (int e = 0; e < m; ++e) g[e * leading + k] = g_pose[e];
      if (J_g_params != nullptr)
        for (int e = 0; e < jacobian_size; ++e) J_g_params[e * leading + k] = J_pose[e];
    }
  }
}

// Per parameter i, the rows of the identification Jacobian's column i that
// can be nonzero, bit r for row r: from the generated header's
// identification_jacobian_nonzero (false where an entry is zero at every
// pose and parameter vector), or every row for a model without that table.
template <GeneratedKinematics K>
inline constexpr std::array<unsigned, K::parameter_count> identification_column_rows = [] {
  std::array<unsigned, K::parameter_count> rows{};
  for (int i = 0; i < K::parameter_count; ++i)
    for (int r = 0; r < K::measurement_size; ++r) {
      bool nonzero = true;
      if constexpr (requires { K::identification_jacobian_nonzero[0]; })
        nonzero = K::identification_jacobian_nonzero[static_cast<std::size_t>(r * K::parameter_count + i)];
      if (nonzero) rows[static_cast<std::size_t>(i)] |= 1u << r;
    }
  return rows;
}();

// One column per measurement: the joint values it was taken at, and what
// was measured (tool position, then for pose measurements the rotation
// vector of the end frame, as the generated `measure` writes g).
template <class K>
using JointSamples = Eigen::Matrix<double, K::dof, Eigen::Dynamic>;
template <class K>
using MeasurementSamples = Eigen::Matrix<double, K::measurement_size, Eigen::Dynamic>;

template <class K>
using ParameterVector = Eigen::Matrix<double, K::parameter_count, 1>;
template <class K>
using ParameterMatrix = Eigen::Matrix<double, K::parameter_count, K::parameter_count>;

}  // namespace kinsynth::runtime
