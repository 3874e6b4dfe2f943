#include "cli/model_argument.hpp"

#include <filesystem>


#include "cli/builtin_robots.hpp"
#include "cli/command_error.hpp"
#include "parse/parser.hpp"
#include "io/joint_table.hpp"
#include "io/urdf_chain.hpp"

namespace kinsynth::cli {

void bind_model_argument(CommandBuilder& command, ModelArgument& argument) {
  command.bind({{"MODEL", &argument.path}, {"--base", &argument.base}, {"--tip", &argument.tip}});
}

Model load_model_argument(const ModelArgument& argument) {
  if (is_urdf_path(argument.path)) {
    if (!std::filesystem::exists(argument.path)) throw CommandError("no URDF file '" + argument.path + "'");
    return model_from_urdf_chain(read_urdf_chain(argument.path, {argument.base, argument.tip}));
  }
  if (!argument.base.empty() || !argument.tip.empty())
    throw CommandError("--base and --tip choose a chain of a URDF model; '" + argument.path + "' is not a .urdf file");
  return load_model_argument(argument.path);
}

Model load_model_argument(const std::string& argument) {
  if (is_urdf_path(argument)) return load_model_argument(ModelArgument{argument, {}, {}});
  if (is_yaml_path(argument)) {
    if (!std::filesystem::exists(argument)) throw CommandError("no joint table file '" + argument + "'");
    return load_joint_table_yaml(argument);
  }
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
