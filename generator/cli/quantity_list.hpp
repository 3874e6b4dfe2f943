// Reads command-line value lists such as "0, 30deg, -0.5rad" or "0.1 0 0.25".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace kinsynth::cli {

struct QuantityText {
  double value;
  std::optional<Motion> dimension;  // set when a unit was written
  double to_si;                     // unit factor (1 without a unit)
};

// Values separated by commas or blanks, each with an optional unit. A unit
// on the last value alone applies to all ("20,10,50mm"); another mix of
// values with and without a unit is refused unless those without are 0.
// `what` names the option in error messages. Throws CommandError.
std::vector<QuantityText> parse_quantity_list(const std::string& text, const std::string& what);

// Joint values for `model`: one per joint, angles for revolute joints and
// lengths for prismatic ones. Throws CommandError.
Eigen::VectorXd parse_joint_values(const Model& model, const std::string& text);

// A point "x,y,z" in metres unless a unit is given. Throws CommandError.
Eigen::Vector3d parse_point(const std::string& text, const std::string& what);

}  // namespace kinsynth::cli
