// A calibrated model written as URDF: either into a copy of the robot's
// original URDF (only the chain's joint origins change; the joint offsets
// are folded into them, since URDF has no zero offsets) or as a fresh chain.
#pragma once

#include <string>

#include "model/model.hpp"
#include "io/urdf_chain.hpp"

namespace kinsynth {

// The text of `original_xml` with the origins of the chain's joints replaced
// so that the chain reproduces `calibrated` (whose joint variables are the
// URDF joint names, as an import gives them). Everything else of the file
// (links, geometry, inertia, other joints, transmissions, comments, and the
// text's layout) is kept byte for byte.
// Throws UrdfError when the model's joints do not match the chain's, or when
// the model's end frame differs from the tip link and no fixed joint after the
// last moving joint can carry the difference.
std::string calibrated_urdf(const std::string& original_xml, const UrdfChain& chain, const Model& calibrated);

// A URDF of the model alone: links base_link, link1..linkN and tip, one
// joint per model joint (named after its variable), the end frame as the
// fixed joint "tip_joint".
std::string model_urdf(const Model& model);

// Rotation r = Rz(yaw) Ry(pitch) Rx(roll), URDF's rpy.
Eigen::Vector3d urdf_rpy(const Eigen::Matrix3d& r);

}  // namespace kinsynth
