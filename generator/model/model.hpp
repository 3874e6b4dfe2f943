// The in-memory manipulator model: an ordered product of elementary
// transforms, the geometric parameters they carry and the joints.
//
// The model never changes once built; every algorithm takes it by const
// reference and keeps its intermediate results elsewhere.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace kinsynth {

enum class Motion { Translation, Rotation };
enum class Axis { X = 0, Y = 1, Z = 2 };

// One of the six elementary motions Tx Ty Tz Rx Ry Rz.
struct Elementary {
  Motion motion = Motion::Translation;
  Axis axis = Axis::X;
  friend bool operator==(const Elementary&, const Elementary&) = default;
};

// "Tx", "Ry", ...
std::string elementary_name(Elementary e);
// Index 0..5 in the paper's canonical block order Tx Ty Tz Rx Ry Rz.
int canonical_index(Elementary e);
Elementary elementary_from_index(int canonical);
char axis_letter(Axis a);

enum class ParameterRole { Base, Link, JointOffset, Tool };
std::string_view role_name(ParameterRole role);

enum class JointType { Revolute, Prismatic };

struct Parameter {
  std::string name;       // "Tx1", "dq2"
  Elementary motion;      // for a joint offset: the joint's own motion
  int block = 0;          // block index (Tx1 -> 1); for a joint offset the joint's number
  ParameterRole role = ParameterRole::Link;
  double nominal = 0.0;   // metres or radians
  bool fixed = false;     // the paper's degree mark: kept at nominal, not identified
  friend bool operator==(const Parameter&, const Parameter&) = default;
};

struct Joint {
  std::string variable;   // "q1"
  JointType type = JointType::Revolute;
  Axis axis = Axis::Z;
  std::size_t offset = 0; // index of the joint's offset parameter in Model::parameters
  double lower = 0.0;     // limits, metres or radians
  double upper = 0.0;
  friend bool operator==(const Joint&, const Joint&) = default;
};

struct Factor {
  enum class Kind { Parameter, Joint, Constant };
  Kind kind = Kind::Parameter;
  Elementary motion;
  std::size_t index = 0;  // into Model::parameters (Parameter) or Model::joints (Joint)
  double value = 0.0;     // Constant only
  friend bool operator==(const Factor&, const Factor&) = default;
};

struct Model {
  std::string name;
  std::vector<Factor> factors;
  std::vector<Parameter> parameters;
  std::vector<Joint> joints;
  std::optional<Eigen::Vector3d> tool_point;  // in the frame at the end of the chain

  std::size_t dof() const { return joints.size(); }
  std::size_t parameter_count() const { return parameters.size(); }
  std::optional<std::size_t> find_parameter(std::string_view name) const;
  std::optional<std::size_t> find_joint(std::string_view variable) const;
  // Nominal values of all parameters, in Model::parameters order.
  Eigen::VectorXd nominal_parameters() const;
  // The tool point, or the origin of the last frame when none is given.
  Eigen::Vector3d tool_point_or_origin() const;
  // Indices of the parameters that are not fixed (those an identification estimates).
  std::vector<std::size_t> free_parameters() const;

  friend bool operator==(const Model&, const Model&) = default;
};

// Default joint limits when a model gives none: a full turn for revolute
// joints, half a metre of stroke for prismatic ones.
inline constexpr double default_revolute_limit = 3.14159265358979323846;
inline constexpr double default_prismatic_lower = 0.0;
inline constexpr double default_prismatic_upper = 0.5;

// Assigns roles after the factors are known: parameters before the first
// joint are Base, after the last joint Tool, joint offsets JointOffset, the
// rest Link.
void assign_roles(Model& model);

}  // namespace kinsynth
