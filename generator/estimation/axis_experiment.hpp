// The axis-identification experiment (paper 5.2) as a whole: its plan
// (each joint moved alone from the zero configuration through D-optimal
// readings) and the identification of every axis from its measurements.
#pragma once

#include <vector>

#include "error/error.hpp"
#include "estimation/axis_identification.hpp"
#include "estimation/least_squares.hpp"

namespace kinsynth {

// Configurations, one per column: for each joint in turn, `readings`
// D-optimal values within its limits with every other joint at zero.
// Throws InputError when zero is outside a joint's limits.
Eigen::MatrixXd axis_experiment_plan(const Model& model, int readings);

struct AxisExperiment {
  std::vector<IdentifiedAxis> axes;  // in joint order
  Model model;                       // eq. (16)-(17) with the tool point measured at zero
};

// The least ratio of a joint's tool-point motion (circle radius, or spread of
// a prismatic joint's points) to the rms residual of its axis fit. Pure
// scatter fits with a ratio near 1; 10 keeps the axis direction's error
// below about 0.1 rad even at the limit.
inline constexpr double min_motion_to_noise = 10.0;

// Groups the measurements by the one joint each moves (the others at zero
// within 1e-12; a measurement at the zero configuration counts for every
// joint) and identifies every axis. `model` gives the joints' order
// and types; its geometry is not used. The radius guess of a revolute
// joint is the spread of its points. Throws InputError naming the
// measurement that moves several joints, or the joint with fewer than three
// readings, whose axis passes through the tool point, or whose motion is not
// min_motion_to_noise times its fit residual; also for a model without joints.
AxisExperiment identify_axes(const Model& model, const Observations& observations);

}  // namespace kinsynth
