// The reference robots compiled into the tool.
#pragma once

#include <string_view>
#include <vector>

namespace kinsynth::cli {

struct BuiltinRobot {
  std::string_view name;
  std::string_view text;  // the model file
};

const std::vector<BuiltinRobot>& builtin_robots();

}  // namespace kinsynth::cli
