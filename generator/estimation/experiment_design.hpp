// Experiment design for identification (paper section 6).
//
// For one axis, the D-optimal readings put the centre of mass of the tool
// points on the axis and make their moment of inertia about it as large as
// possible: unit vectors (cos q_i, sin q_i) summing to zero for a revolute
// joint (eq. 26'), half of the readings at each end of the stroke for a
// prismatic one. For a chain, the plan is the product of the per-axis sets.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "error/error.hpp"
#include "model/model.hpp"

namespace kinsynth {

// m readings within [lower, upper] maximising the determinant of the axis
// information matrix. For a revolute joint whose range holds the equally
// spaced set 2*pi*i/m + alpha that set is returned (centred in the range);
// otherwise the readings are optimised numerically within the range.
// Throws InputError for m < 2 or an empty range.
std::vector<double> optimal_axis_readings(JointType type, int m, double lower, double upper);

// The "known" plan the paper compares against: m readings spread uniformly
// over [lower, upper], both ends included. A revolute range of a full turn
// or more would put two readings on the same angle (-180 and 180 deg), so
// there the m readings are spread over one turn from `lower`, 2*pi/m apart.
std::vector<double> uniform_axis_readings(JointType type, int m, double lower, double upper);

// The scalar error measure of an axis direction (eq. 25, 27):
// eps = sigma * sqrt(trace(pinv(sum skew(p_i)^T skew(p_i)))) over the
// centred images p_i (circle of radius r, or the line q_i), counting only the
// directions the motion observes (two for a prismatic joint).
double axis_orientation_error(JointType type, const std::vector<double>& readings, double radius, double sigma);

// The number of configurations of the product of per-joint sets of the given
// sizes, or nullopt when it exceeds `limit` (so that it never overflows).
std::optional<Eigen::Index> product_plan_size(const std::vector<std::size_t>& sizes, Eigen::Index limit);

// The largest product plan built unless the caller asks for more.
inline constexpr Eigen::Index default_product_plan_limit = 1'000'000;

// All combinations of per-joint reading sets: one configuration per column.
// Throws InputError when there would be more than `limit`.
Eigen::MatrixXd product_plan(const std::vector<std::vector<double>>& per_joint,
                             Eigen::Index limit = default_product_plan_limit);

}  // namespace kinsynth
