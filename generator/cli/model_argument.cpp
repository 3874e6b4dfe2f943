#include "cli/model_argument.hpp"

#include <filesystem>

#include "cli/builtin_robots.hpp"
#include "cli/command_error.hpp"
#include "parse/parser.hpp"

namespace kinsynth::cli {

Model load_model_argument(const std::string& argument) {
  if (std::filesystem::exists(argument)) return load_model(argument);
  std::string names;
  for (const BuiltinRobot& r : builtin_robots()) {
    if (r.name == argument) return parse_model(r.text, "builtin:" + std::string(r.name));
    names += (names.empty() ? "" : ", ") + std::string(r.name);
  }
  throw CommandError("no model file '" + argument + "' and no built-in robot of that name (built-in: " +
                     names + ")");
}

}  // namespace kinsynth::cli
