// The one rule for "this point lies on that axis", shared by the closed
// forms of the analysis (the count s), the rank decision (columns too small
// to resolve) and the synthesis rules (a rotation about the tool point that
// coincides with a joint's).
//
// Why 1e-6 of the arm's size: the aggregated Jacobian's entries are computed
// from positions of the arm's size L with rounding of about 1e-16 L. A
// column whose norm is a fraction f of the largest one carries that rounding
// as a relative error of 1e-16 / f, and the rank counts singular values above
// 1e-10 of the largest (RankDecision::relative_threshold); so below f = 1e-6
// the column's own noise would reach the threshold and could count as rank.
// A tool point closer than 1e-6 L to an axis gives such columns (the joint's
// offset moves it by the distance only), so the data cannot tell it from a
// point on the axis, and it is taken to be on it.
#pragma once

#include <string>

#include <Eigen/Core>

#include "model/model.hpp"

namespace kinsynth {

inline constexpr double resolvable_fraction = 1e-6;

// The arm's size: the largest distance from the base origin of any frame of
// the chain or of the tool point, at q = 0 and nominal parameters (1 m for a
// chain that never leaves the origin).
double characteristic_length(const Model& model, const Eigen::Vector3d& tool_point);

// resolvable_fraction x characteristic_length: distances below it count as zero.
double on_axis_tolerance(const Model& model, const Eigen::Vector3d& tool_point);

// A tool point closer to the last (revolute) axis than on_axis_tolerance()
// cannot be told from a point on it, so it is moved onto it: the analysis
// and the synthesis then treat it alike (s counts the axis, and the columns
// it would barely move are exact zeros). `moved` is the distance (0 when
// the point stays: on the axis to rounding, or resolvably off it).
struct ToolPointOnAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // in the end frame
  double moved = 0.0;
  double tolerance = 0.0;
  std::string joint;  // the last joint's variable
};
ToolPointOnAxis snap_to_last_axis(const Model& model, const Eigen::Vector3d& tool_point);

}  // namespace kinsynth
