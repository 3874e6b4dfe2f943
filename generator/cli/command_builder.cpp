#include "cli/command_builder.hpp"

#include <algorithm>

#include <CLI/CLI.hpp>

#include "cli/option_values.hpp"
#include "error/internal_error.hpp"

namespace kinsynth::cli {
namespace {

CLI::Option* add_to(CLI::App& command, const OptionSpec& spec, const OptionField& field) {
  return std::visit(
      [&](auto* value) -> CLI::Option* {
        if constexpr (std::is_same_v<decltype(value), bool*>)
          return command.add_flag(spec.name, *value, spec.help);
        else
          return command.add_option(spec.name, *value, spec.help);
      },
      field);
}

}  // namespace

CommandBuilder::CommandBuilder(CLI::App& app, std::string_view name) : app_(app), spec_(command_spec(name)) {}

CommandBuilder& CommandBuilder::bind(std::initializer_list<std::pair<std::string_view, OptionField>> fields) {
  for (const auto& [name, field] : fields) {
    const bool listed = std::any_of(spec_.options.begin(), spec_.options.end(),
                                    [&](const OptionSpec& o) { return o.name == name; });
    KINSYNTH_ASSERT_INVARIANT(listed, "command_line.yaml lists no option " + std::string(name) + " for " + spec_.name);
    const bool again = std::any_of(fields_.begin(), fields_.end(), [&](const auto& f) { return f.first == name; });
    KINSYNTH_ASSERT_INVARIANT(!again, spec_.name + " binds option " + std::string(name) + " twice");
    fields_.emplace_back(std::string(name), field);
  }
  return *this;
}

void CommandBuilder::run(std::function<void()> work) {
  CLI::App* command = app_.add_subcommand(spec_.name, spec_.about);
  for (const OptionSpec& spec : spec_.options) {
    const auto field = std::find_if(fields_.begin(), fields_.end(), [&](const auto& f) { return f.first == spec.name; });
    KINSYNTH_ASSERT_INVARIANT(field != fields_.end(), spec_.name + " leaves option " + spec.name + " unbound");
    CLI::Option* option = add_to(*command, spec, field->second);
    if (spec.required) option->required();
    if (spec.integers) option->check(integer_in(spec.integers->first, spec.integers->second));
    if (spec.non_negative_integer) option->check(non_negative_integer());
    if (!spec.choices.empty()) option->check(CLI::IsMember(spec.choices));
  }
  command->callback(std::move(work));
}

}  // namespace kinsynth::cli
