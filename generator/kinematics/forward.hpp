// Numeric forward kinematics of a Model at any joint values and any
// parameter values (not only the nominal ones).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "model/model.hpp"

namespace kinsynth {

// The homogeneous transform of one elementary motion by `value`
// (metres for a translation, radians for a rotation).
Eigen::Isometry3d elementary_transform(Elementary e, double value);

// The value a factor contributes: its parameter, its joint variable plus the
// joint's offset parameter, or its constant.
double factor_value(const Model& model, const Factor& f, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& params);

// Base-to-end transform, the product of all factors. `q` has dof() entries,
// `params` parameter_count() entries.
Eigen::Isometry3d forward_kinematics(const Model& model, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& params);

// frames[k] = product of factors 0..k, so frames.back() is the end frame.
// `frames` is resized to the factor count (no allocation once it has the size).
void chain_frames(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& params,
                  std::vector<Eigen::Isometry3d>& frames);

}  // namespace kinsynth
