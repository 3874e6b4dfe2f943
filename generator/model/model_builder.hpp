// Builds a Model factor by factor, keeping parameter names, joint offsets
// and roles consistent. Used by the parser, the DH conversion, the complete
// model construction and the synthesis.
#pragma once

#include <string>
#include <unordered_set>

#include "model/model.hpp"
#include "model/model_error.hpp"

namespace kinsynth {

class ModelBuilder {
 public:
  explicit ModelBuilder(std::string name = {});

  // A parameter factor named after its block: (Tx, 1) -> "Tx1".
  // Throws ModelError when the name is already taken.
  std::size_t add_parameter(Elementary e, int block, double nominal = 0.0, bool fixed = false);
  // A joint factor e(variable) with its offset parameter "d" + variable.
  std::size_t add_joint(Elementary e, const std::string& variable, double offset_nominal = 0.0,
                        bool offset_fixed = false);
  void add_constant(Elementary e, double value);
  void set_limits(std::size_t joint, double lower, double upper);
  void set_tool_point(const Eigen::Vector3d& p);
  void set_name(std::string name);

  const Model& peek() const { return model_; }
  // For changing values in place (nominals, limits), not names: the
  // builder indexes names to keep each addition constant-time.
  Model& edit() { return model_; }
  // Assigns roles and returns the finished model.
  Model build() &&;

 private:
  Model model_;
  std::unordered_set<std::string> parameter_names_, joint_variables_;
};

// "Tx" + "1": the name of a block member.
std::string block_member_name(Elementary e, int block);

}  // namespace kinsynth
