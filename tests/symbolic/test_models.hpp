// Models and evaluation points shared by the symbolic kinematics tests.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace kinsynth::testing {

// The reference robots of examples/robots.
std::vector<Model> reference_robots();

// Random parameter values away from nominal, except that fixed parameters
// stay at nominal when `fixed_at_nominal` (a symbolic chain that folds them
// into numbers knows only their nominal values).
Eigen::VectorXd random_parameters(const Model& model, std::mt19937& rng, bool fixed_at_nominal);

// The model with no parameter fixed: its symbolic chain has a symbol for
// every parameter (the tool folds fixed ones into their nominal numbers).
Model all_parameters_free(Model model);

}  // namespace kinsynth::testing
