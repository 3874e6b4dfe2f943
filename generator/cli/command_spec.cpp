#include "cli/command_spec.hpp"

#include <algorithm>
#include <map>

#include <yaml-cpp/yaml.h>

#include "cli/command_line_text.hpp"
#include "cli/option_values.hpp"
#include "error/internal_error.hpp"

namespace kinsynth::cli {
namespace {

constexpr std::string_view limit_name = "max_configurations";

[[noreturn]] void malformed(const std::string& where, const std::string& what) {
  throw InternalError("a well-formed command-line specification", "command_line.yaml, " + where + ": " + what,
                      {__FILE__, __LINE__, __func__});
}

std::string text_of(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsScalar()) malformed(where, "a text expected");
  return node.as<std::string>();
}

std::string with_limit(std::string help, long long max_configurations) {
  const std::string placeholder = "{" + std::string(limit_name) + "}";
  for (auto at = help.find(placeholder); at != std::string::npos; at = help.find(placeholder, at))
    help.replace(at, placeholder.size(), std::to_string(max_configurations));
  return help;
}

long long bound_of(const YAML::Node& node, long long max_configurations, const std::string& where) {
  const std::string text = text_of(node, where);
  if (text == limit_name) return max_configurations;
  try {
    std::size_t used = 0;
    const long long value = std::stoll(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  malformed(where, "integer bound '" + text + "' is neither a number nor " + std::string(limit_name));
}

OptionSpec option_of(const YAML::Node& node, long long max_configurations, const std::string& where) {
  static const std::vector<std::string> keys = {"name", "help", "required", "integers", "non_negative_integer",
                                                "choices"};
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) malformed(where, "unknown key '" + key + "'");
  }
  OptionSpec o;
  o.name = text_of(node["name"], where);
  const std::string at = where + ", option " + o.name;
  o.help = with_limit(text_of(node["help"], at), max_configurations);
  if (node["required"]) o.required = node["required"].as<bool>();
  if (const YAML::Node bounds = node["integers"]) {
    if (!bounds.IsSequence() || bounds.size() != 2) malformed(at, "integers: [lowest, highest] expected");
    o.integers = {{bound_of(bounds[0], max_configurations, at), bound_of(bounds[1], max_configurations, at)}};
    if (o.integers->first > o.integers->second) malformed(at, "integers: lowest above highest");
  }
  if (node["non_negative_integer"]) o.non_negative_integer = node["non_negative_integer"].as<bool>();
  if (const YAML::Node choices = node["choices"]) {
    if (!choices.IsSequence() || choices.size() == 0) malformed(at, "choices: a list expected");
    for (const YAML::Node& c : choices) o.choices.push_back(text_of(c, at));
  }
  return o;
}

using Groups = std::map<std::string, std::vector<OptionSpec>, std::less<>>;

// A group's options where `use` names it; an option named again replaces the
// help of the one already listed and keeps its place.
std::vector<OptionSpec> options_of(const YAML::Node& list, const Groups& groups, long long max_configurations,
                                   const std::string& where) {
  std::vector<OptionSpec> options;
  if (!list) return options;
  if (!list.IsSequence()) malformed(where, "options: a list expected");
  for (const YAML::Node& entry : list) {
    if (const YAML::Node use = entry["use"]) {
      const std::string group = text_of(use, where);
      const auto found = groups.find(group);
      if (found == groups.end()) malformed(where, "use: no group '" + group + "'");
      for (const OptionSpec& o : found->second) {
        if (std::any_of(options.begin(), options.end(), [&](const OptionSpec& had) { return had.name == o.name; }))
          malformed(where, "use: " + group + " repeats option " + o.name);
        options.push_back(o);
      }
      continue;
    }
    OptionSpec o = option_of(entry, max_configurations, where);
    const auto had = std::find_if(options.begin(), options.end(), [&](const OptionSpec& x) { return x.name == o.name; });
    if (had == options.end()) {
      options.push_back(std::move(o));
    } else if (o.required || o.integers || o.non_negative_integer || !o.choices.empty()) {
      malformed(where, "option " + o.name + " listed again may change its help only");
    } else {
      had->help = std::move(o.help);
    }
  }
  return options;
}

}  // namespace

std::vector<CommandSpec> parse_command_line_spec(std::string_view yaml_text, long long max_configurations) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    malformed("line " + std::to_string(e.mark.line + 1), e.msg);
  }
  try {
    Groups groups;
    for (const auto& group : root["groups"]) {
      const std::string name = group.first.as<std::string>();
      groups[name] = options_of(group.second, groups, max_configurations, "group " + name);
    }
    std::vector<CommandSpec> commands;
    if (!root["commands"] || !root["commands"].IsSequence()) malformed("top level", "commands: a list expected");
    for (const YAML::Node& c : root["commands"]) {
      CommandSpec spec;
      spec.name = text_of(c["name"], "a command");
      const std::string where = "command " + spec.name;
      spec.about = text_of(c["about"], where);
      spec.options = options_of(c["options"], groups, max_configurations, where);
      commands.push_back(std::move(spec));
    }
    return commands;
  } catch (const YAML::Exception& e) {
    malformed("line " + std::to_string(e.mark.line + 1), e.msg);
  }
}

const std::vector<CommandSpec>& command_line_spec() {
  static const std::vector<CommandSpec> spec = parse_command_line_spec(command_line_text(), max_configurations);
  return spec;
}

const CommandSpec& command_spec(std::string_view name) {
  const std::vector<CommandSpec>& all = command_line_spec();
  const auto found = std::find_if(all.begin(), all.end(), [&](const CommandSpec& c) { return c.name == name; });
  if (found == all.end()) malformed("commands", "no command '" + std::string(name) + "'");
  return *found;
}

}  // namespace kinsynth::cli
