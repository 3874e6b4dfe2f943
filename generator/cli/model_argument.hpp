// Resolves a MODEL argument: a model file (.kin), a URDF file (.urdf, with
// --base and --tip choosing the chain), or the name of a built-in reference
// robot when no such file exists.
#pragma once

#include <string>
#include <string_view>

#include "cli/command_builder.hpp"
#include "model/model.hpp"

namespace kinsynth::cli {

struct ModelArgument {
  std::string path;
  std::string base;  // URDF only: first link of the chain (default: the root)
  std::string tip;   // URDF only: last link of the chain (default: the only leaf)
};

// Binds the positional MODEL and the --base/--tip options.
void bind_model_argument(CommandBuilder& command, ModelArgument& argument);

// Throws ParseError (bad model text), UrdfError (bad URDF) or CommandError
// (nothing by that name; --base/--tip given for a model that is no URDF).
Model load_model_argument(const ModelArgument& argument);
Model load_model_argument(const std::string& argument);

}  // namespace kinsynth::cli
