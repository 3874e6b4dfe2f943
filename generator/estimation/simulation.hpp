// Simulated measurements, for planning, studies and trying the tool
// without a measuring rig. Every draw goes through analysis/seeded_random.hpp,
// so a seeded engine gives the same data with any standard library.
#pragma once

#include <random>

#include <Eigen/Core>

#include "estimation/least_squares.hpp"
#include "model/model.hpp"

namespace kinsynth {

// The standard deviations of a simulated rig's noise: per position
// coordinate (metres) and, for Pose, per axis of a small rotation applied
// on the left (radians).
struct MeasurementNoise {
  double position = 0, orientation = 0;
};

// Measurements of the model with parameter values `params` at the plan's
// configurations, with Gaussian noise on every coordinate.
Observations simulate_observations(const Model& model, Measurement m, const Eigen::MatrixXd& plan,
                                   const Eigen::VectorXd& params, const MeasurementNoise& noise, std::mt19937_64& rng);

// The measurements without noise, and the noise added to given ones (as
// simulate_observations draws it: per measurement its position, then its
// orientation), so that noise can be added to a transformed rig's
// measurements (a camera on the flange: the inverted poses, invert_poses).
Observations noise_free_observations(const Model& model, Measurement m, const Eigen::MatrixXd& plan,
                                     const Eigen::VectorXd& params);
void add_measurement_noise(Observations& obs, Measurement m, const MeasurementNoise& noise, std::mt19937_64& rng);

// The same with `sigma` for both, metres and radians.
Observations simulate_observations(const Model& model, Measurement m, const Eigen::MatrixXd& plan,
                                   const Eigen::VectorXd& params, double sigma, std::mt19937_64& rng);

// Nominal values plus normal errors of the given spreads on every non-fixed
// parameter: `length_error` metres for translations, `angle_error` radians
// for rotations.
Eigen::VectorXd perturbed_parameters(const Model& model, double length_error, double angle_error, std::mt19937_64& rng);

// Configurations drawn uniformly within the joint limits, one per column.
Eigen::MatrixXd random_configurations(const Model& model, int count, std::mt19937_64& rng);

}  // namespace kinsynth
