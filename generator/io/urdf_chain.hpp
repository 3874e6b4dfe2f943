// The serial chain of a URDF file between two links, read with urdfdom, and
// the kinematic model it becomes.
//
// URDF writes each joint as a constant origin (xyz, then rpy = Rz(yaw)
// Ry(pitch) Rx(roll)) followed by a motion about or along its axis; fixed
// joints are origins only. The model keeps the URDF joint names as its joint
// variables, so measurement files can carry ROS names.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "model/model.hpp"
#include "model/model_error.hpp"

namespace kinsynth {

// A URDF that cannot be read, or a chain that cannot be modelled. The
// message names the file and the offending joint or link.
class UrdfError : public ModelError {
 public:
  using ModelError::ModelError;
};

struct UrdfChainOptions {
  std::string base;  // empty: the root link
  std::string tip;   // empty: the only leaf link
};

struct UrdfJoint {
  enum class Type { Fixed, Revolute, Continuous, Prismatic };
  std::string name;
  Type type = Type::Fixed;
  std::string parent_link, child_link;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent link frame -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  double lower = 0.0, upper = 0.0;                           // metres or radians
  bool moves() const { return type != Type::Fixed; }
};

struct UrdfChain {
  std::string source;  // the file, for messages
  std::string robot;
  std::string base, tip;
  std::vector<UrdfJoint> joints;  // from base to tip
};

bool is_urdf_path(const std::string& path);

// Reads the file with urdfdom and extracts the chain. Throws UrdfError.
UrdfChain read_urdf_chain(const std::string& path, const UrdfChainOptions& options = {});
// The same from text; `source` names it in messages.
UrdfChain parse_urdf_chain(const std::string& xml, const std::string& source, const UrdfChainOptions& options = {});

// The chain as a model: constant factors for the origins (fixed joints are
// folded into them), a joint factor per moving joint with the URDF's limits.
// A joint about +x, +y or +z becomes Rx, Ry or Rz; any other axis a is
// written A Rz(q) A^-1 with constants A (A z = a). Tip frame = end frame.
Model model_from_urdf_chain(const UrdfChain& chain);

// The frame alignment K_i of each moving joint: the link frame right after
// the joint is the model's frame right after its joint factor times K_i.
Eigen::Isometry3d joint_alignment(const UrdfJoint& joint);

// The transform from the parent link to the child link of a joint at value q.
Eigen::Isometry3d joint_transform(const UrdfJoint& joint, double q);

}  // namespace kinsynth
