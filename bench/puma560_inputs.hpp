// The PUMA-560 inputs every benchmark of bench_puma560 shares: a model, a
// pool of random configurations inside the joint limits and a parameter
// vector off nominal, so that no benchmark can profit from special values.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "model/model.hpp"

namespace kinsynth::bench {

struct Puma560Inputs {
  Model model;
  std::vector<Eigen::VectorXd> configurations;  // dof() entries each
  Eigen::VectorXd parameters;                   // all parameters, Model::parameters order
  std::vector<std::size_t> free_indices;        // Model::free_parameters(), computed once
  std::vector<double> free_parameters;          // their values, as the generated code takes them
};

// The DH model of examples/robots/puma560.kin, the one KDL also builds:
// for forward kinematics and the joint Jacobian.
const Puma560Inputs& puma560_dh_inputs();
// The model `kinsynth synthesize --measure position` reduces it to (25
// identifiable parameters): for the identification Jacobian.
const Puma560Inputs& puma560_reduced_inputs();

// The DH inputs' configuration pool as one contiguous array (pose i at
// i * dof), the layout of the batch entry points.
std::vector<double> packed_configurations();

// Cycles through the configurations; the pool is a power of two.
inline constexpr std::size_t configuration_count = 256;
inline std::size_t next_configuration(std::size_t i) { return (i + 1) % configuration_count; }

}  // namespace kinsynth::bench
