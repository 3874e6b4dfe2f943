// The axis-identification experiment (paper 5.2) as a whole: its plan
// (each joint moved alone through D-optimal readings, the others at rest)
// and the identification of every axis from its measurements.
//
// The paper rests the other joints at zero. A joint whose limits exclude
// zero (a Franka Panda's elbow, [-3.07, -0.07] rad) cannot rest there, so
// the rest configuration is any one within the limits: zero where allowed,
// else the middle of the joint's range. The axes do not depend on it; the
// model built from them does, by joint offsets that make its zero the
// joints' zero.
#pragma once

#include <vector>

#include "error/error.hpp"
#include "estimation/axis_identification.hpp"
#include "estimation/least_squares.hpp"

namespace kinsynth {

// The rest configuration of the plan: per joint, 0 when its limits allow
// it, else the middle of its limits.
Eigen::VectorXd axis_experiment_rest(const Model& model);

// Configurations, one per column: for each joint in turn, `readings`
// D-optimal values within its limits with every other joint at rest
// (axis_experiment_rest).
Eigen::MatrixXd axis_experiment_plan(const Model& model, int readings);

struct AxisExperiment {
  std::vector<IdentifiedAxis> axes;  // in joint order, as identified (x at the tool for the reading 0)
  Eigen::VectorXd rest;              // the joint values at rest, read from the data
  Model model;                       // eq. (16)-(17), with the tool point measured at rest
};

// The least ratio of a joint's tool-point motion (circle radius, or spread of
// a prismatic joint's points) to the rms residual of its axis fit. Pure
// scatter fits with a ratio near 1; 10 keeps the axis direction's error
// below about 0.1 rad even at the limit.
inline constexpr double min_motion_to_noise = 10.0;

// Groups the measurements by the one joint each moves (the others at rest
// within 1e-12; a measurement at the rest configuration counts for every
// joint) and identifies every axis. A joint's rest value is the value most
// measurements give it (with several joints, each rests in all but its own
// readings; ties go to the value nearest zero). `model` gives the joints' order
// and types; its geometry is not used. The radius guess of a revolute
// joint is the spread of its points. Throws InputError naming the
// measurement that moves several joints, or the joint with fewer than three
// readings, whose axis passes through the tool point, or whose motion is not
// min_motion_to_noise times its fit residual; also for a model without joints.
AxisExperiment identify_axes(const Model& model, const Observations& observations);

}  // namespace kinsynth
