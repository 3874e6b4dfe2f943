// Random joint configurations within the joint limits, reproducible from a
// seed on every platform (the paper: random q_i avoid an accidental rank drop).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "error/error.hpp"
#include "model/model.hpp"

namespace kinsynth {

// dof x m, each column uniform within the limits: draw_uniform of
// analysis/seeded_random.hpp on std::mt19937_64(seed), so the same seed gives
// the same configurations with any standard library.
// Throws InputError naming the joint when its limits leave no
// range (upper - lower below 1e-9 m or rad, or not finite).
Eigen::MatrixXd sample_configurations(const Model& model, int samples, std::uint64_t seed);

}  // namespace kinsynth
