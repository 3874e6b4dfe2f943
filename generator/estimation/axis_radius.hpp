// The radius r of eq. (25): how far the tool point is from a joint's axis.
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "model/model.hpp"

namespace kinsynth {

// Radius of the circle the tool point describes about joint `joint`'s axis
// at configuration `q`, with the model's nominal geometry. Zero when the
// tool point lies on the axis. A joint index beyond the model's joints is
// an InternalError.
double tool_point_axis_radius(const Model& model, std::size_t joint, const Eigen::VectorXd& q);

}  // namespace kinsynth
