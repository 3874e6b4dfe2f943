// Forward kinematics as JSON (SI units: metres, radians), for `fk --json`
// (schema in docs/estimation.md).
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "model/model.hpp"

namespace kinsynth {

// {model, joints, q, transform (4 rows of 4), position, rotation_vector,
// rpy, tool_point?} of the end frame `end` at joint values `q`.
std::string fk_json(const Model& model, const Eigen::VectorXd& q, const Eigen::Isometry3d& end);

}  // namespace kinsynth
