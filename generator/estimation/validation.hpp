// How well a model predicts measurements it was not fitted to: the
// distance between each measured tool point and the model's (and for pose
// data the angle between the orientations), per pose and overall.
//
// For a relative rig the measuring frame's placement belongs to the rig,
// not to the robot, so it is fitted to the validation data first (closed
// form, then refined with the robot held fixed); the errors are what is
// left after that fit.
#pragma once

#include <optional>
#include <vector>

#include "analysis/measurement.hpp"
#include "error/error.hpp"
#include "estimation/least_squares.hpp"
#include "kinematics/block_decomposition.hpp"

namespace kinsynth {

struct ErrorStatistics {
  double mean = 0, rms = 0, max = 0;
  long worst = -1;  // 0-based pose of the maximum
};

struct ModelValidation {
  long poses = 0;
  std::vector<double> position_error;     // metres, per pose
  std::vector<double> orientation_error;  // radians, per pose (pose data only)
  ErrorStatistics position, orientation;
  bool has_orientation = false;
  std::optional<BlockValues> placement;   // relative rigs: the fitted placement
  std::vector<long> pose_numbers;         // per pose, its number in the file (Observations::pose_numbers)
  // Per pose, the RMS over its coordinates of the residual as the fit
  // weighs it (Observations::coordinate_scale and weights; a position's
  // metres, a pose's orientation scaled to them by --orientation-sigma),
  // so that it compares with the fit's residual sigma as the fit's
  // standardised residuals do.
  std::vector<double> weighted_error;
};

ErrorStatistics error_statistics(const std::vector<double>& errors);

// The angle (radians) between a measured orientation, as its rotation
// vector, and a model's rotation: |log(R_measured R_model^T)|.
double orientation_error(const Eigen::Vector3d& measured_rotation_vector, const Eigen::Matrix3d& model_rotation);

// Throws InputError when the data are empty or not finite, or a
// relative rig's placement cannot be fitted.
ModelValidation validate_model(const Model& robot, MeasurementKind kind, const Observations& obs);

// The validation's poses (0-based) whose weighted_error exceeds k sigma,
// largest first: with sigma the fit's residual sigma, poses the model
// misses by far more than the noise it was fitted to, likely bad
// measurements. Bad measurements are held out as well as fitted, and a few
// of them make a validation's mean and RMS theirs. None when sigma is not
// positive.
std::vector<std::size_t> validation_outliers(const ModelValidation& v, double sigma, double k);

// The measurements at the given columns.
Observations select_observations(const Observations& obs, const std::vector<Eigen::Index>& columns);

}  // namespace kinsynth
