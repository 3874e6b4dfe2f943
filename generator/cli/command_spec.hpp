// The command line's specification: every command's description and its
// options in the order help lists them, read from command_line.yaml (which
// is compiled in) with its groups expanded. The help texts and checks live
// there, once; the commands' code only binds options to fields
// (command_builder.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace kinsynth::cli {

struct OptionSpec {
  std::string name;  // "--out", or "MODEL" for a positional argument
  std::string help;
  bool required = false;
  std::optional<std::pair<long long, long long>> integers;  // digits only, within both bounds
  bool non_negative_integer = false;                        // digits only, 0 to 2^64 - 1
  std::vector<std::string> choices;                         // empty: any value

  bool positional() const { return !name.starts_with('-'); }
};

struct CommandSpec {
  std::string name;
  std::string about;
  std::vector<OptionSpec> options;
};

// Parses a specification in the format command_line.yaml describes;
// `max_configurations` replaces that name in integer bounds and
// `{max_configurations}` in help texts. Throws InternalError naming the
// command or group and the entry for a malformed specification (the
// compiled-in one is the tool's own, so a fault in it is the tool's).
std::vector<CommandSpec> parse_command_line_spec(std::string_view yaml_text, long long max_configurations);

// The compiled-in specification, parsed once.
const std::vector<CommandSpec>& command_line_spec();

// Throws InternalError for a command the specification does not have.
const CommandSpec& command_spec(std::string_view name);

}  // namespace kinsynth::cli
