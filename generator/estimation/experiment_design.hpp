// Experiment design for identification (paper section 6).
//
// For one axis, the D-optimal readings put the centre of mass of the tool
// points on the axis and make their moment of inertia about it as large as
// possible: unit vectors (cos q_i, sin q_i) summing to zero for a revolute
// joint (eq. 26'), half of the readings at each end of the stroke for a
// prismatic one. For a chain, the plan is the product of the per-axis sets.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "model/model.hpp"

namespace kinsynth {

// m readings within [lower, upper] maximising the determinant of the axis
// information matrix. For a revolute joint whose range holds the equally
// spaced set 2*pi*i/m + alpha that set is returned (centred in the range);
// otherwise the readings are optimised numerically within the range.
// Throws std::invalid_argument for m < 2 or an empty range.
std::vector<double> optimal_axis_readings(JointType type, int m, double lower, double upper);

// The "known" plan the paper compares against: m readings spread uniformly
// over [lower, upper], both ends included.
std::vector<double> uniform_axis_readings(int m, double lower, double upper);

// The scalar error measure of an axis direction (eq. 25, 27):
// eps = sigma * sqrt(trace(pinv(sum skew(p_i)^T skew(p_i)))) over the
// centred images p_i (circle of radius r, or the line q_i), counting only the
// directions the motion observes (two for a prismatic joint).
double axis_orientation_error(JointType type, const std::vector<double>& readings, double radius, double sigma);

// All combinations of per-joint reading sets: one configuration per column.
Eigen::MatrixXd product_plan(const std::vector<std::vector<double>>& per_joint);

}  // namespace kinsynth
