// Numeric forward kinematics of a Model at any joint values and any
// parameter values (not only the nominal ones).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "model/model.hpp"

namespace kinsynth {

// Joint values and parameter values as the numeric kinematics takes them:
// any vector of doubles with contiguous storage (an Eigen::VectorXd, a
// column of an Eigen::MatrixXd) is seen in place, without a copy; anything
// else (a row, an expression) is evaluated into a temporary first.
using VectorIn = Eigen::Ref<const Eigen::VectorXd>;

// The sizes every function here relies on: `q` has dof() entries, `params`
// parameter_count() entries. A mismatch is a caller's broken invariant and
// throws InternalError naming both sizes.
void check_kinematics_arguments(const Model& model, const VectorIn& q, const VectorIn& params);

// The homogeneous transform of one elementary motion by `value`
// (metres for a translation, radians for a rotation).
Eigen::Isometry3d elementary_transform(Elementary e, double value);

// The value a factor contributes: its parameter, its joint variable plus the
// joint's offset parameter, or its constant.
double factor_value(const Model& model, const Factor& f, const VectorIn& q, const VectorIn& params);

// Base-to-end transform, the product of all factors.
Eigen::Isometry3d forward_kinematics(const Model& model, const VectorIn& q, const VectorIn& params);

// frames[k] = product of factors 0..k, so frames.back() is the end frame.
// `frames` is resized to the factor count (no allocation once it has the size).
void chain_frames(const Model& model, const VectorIn& q, const VectorIn& params,
                  std::vector<Eigen::Isometry3d>& frames);

}  // namespace kinsynth
