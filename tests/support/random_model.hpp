// Seeded random models for property tests: any mix of parameter blocks,
// single parameters, revolute and prismatic joints on any axis, constants,
// fixed marks, nominal values, limits and a tool point.
#pragma once

#include <random>

#include "model/model.hpp"

namespace kinsynth::testing {

struct RandomModelOptions {
  int min_joints = 1;
  int max_joints = 7;
  // Probability that a block member, a joint offset or a whole block is fixed.
  double fixed_probability = 0.2;
  double constant_probability = 0.3;
  double tool_point_probability = 0.5;
};

// A model built through ModelBuilder, so it is valid by construction; the
// same generator state always gives the same model.
Model random_model(std::mt19937& rng, const RandomModelOptions& options = {});

// Joint values inside the model's limits.
Eigen::VectorXd random_joint_values(const Model& model, std::mt19937& rng);

// The nominal parameters plus a uniform perturbation of up to `size`
// (metres or radians), the scale of real geometric errors.
Eigen::VectorXd perturbed_parameters(const Model& model, std::mt19937& rng, double size = 0.01);

}  // namespace kinsynth::testing
