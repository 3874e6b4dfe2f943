// What runtime/ needs from a generated model: the `Kinematics` struct of a
// header written by `kinsynth generate`, or any type with the same members.
#pragma once

// The runtime states its requirement where a consumer meets it first: it is
// written with concepts (C++20). The generated headers alone need only C++17.
#if defined(_MSVC_LANG) ? _MSVC_LANG < 202002L : __cplusplus < 202002L
#error "kinsynth runtime needs C++20 (compile with -std=c++20); the generated model headers alone need C++17"
#endif

#include <concepts>

#include <Eigen/Core>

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
