// The command-line specification: its format is read strictly, and the
// compiled-in one and the commands' code agree option for option.
#include <doctest/doctest.h>

#include <algorithm>
#include <set>

#include <CLI/CLI.hpp>

#include "cli/command_spec.hpp"
#include "cli/commands.hpp"
#include "error/internal_error.hpp"

namespace kinsynth::cli {
namespace {

constexpr std::string_view two_groups = R"(
groups:
  out:
    - name: --out
      help: file to write
    - name: --count
      integers: [1, max_configurations]
      help: at most {max_configurations}
commands:
  - name: run
    about: runs
    options:
      - name: MODEL
        required: true
        help: the model
      - use: out
      - name: --out
        help: the run's file
)";

std::string what_of(std::string_view text) {
  try {
    parse_command_line_spec(text, 7);
  } catch (const InternalError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("groups expand in place, a later entry replaces the help only, limits are substituted") {
  const std::vector<CommandSpec> spec = parse_command_line_spec(two_groups, 7);
  REQUIRE(spec.size() == 1);
  const CommandSpec& run = spec[0];
  CHECK(run.name == "run");
  CHECK(run.about == "runs");
  REQUIRE(run.options.size() == 3);
  CHECK(run.options[0].name == "MODEL");
  CHECK(run.options[0].positional());
  CHECK(run.options[0].required);
  CHECK(run.options[1].name == "--out");
  CHECK(run.options[1].help == "the run's file");
  CHECK(run.options[2].name == "--count");
  CHECK(run.options[2].help == "at most 7");
  REQUIRE(run.options[2].integers);
  CHECK(run.options[2].integers->first == 1);
  CHECK(run.options[2].integers->second == 7);
}

TEST_CASE("a malformed specification is an internal error naming the entry") {
  auto with = [](std::string_view from, std::string_view to) {
    std::string text(two_groups);
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  CHECK(what_of(with("use: out", "use: missing")).find("command run: use: no group 'missing'") != std::string::npos);
  CHECK(what_of(with("required: true", "requred: true")).find("unknown key 'requred'") != std::string::npos);
  CHECK(what_of(with("[1, max_configurations]", "[1, lots]")).find("integer bound 'lots'") != std::string::npos);
  CHECK(what_of(with("[1, max_configurations]", "[9, 2]")).find("lowest above highest") != std::string::npos);
  CHECK(what_of(with("help: the run's file", "required: true\n        help: x"))
            .find("option --out listed again may change its help only") != std::string::npos);
  CHECK(what_of(with("help: the model", "")).find("option MODEL: a text expected") != std::string::npos);
  CHECK(what_of("commands: [").find("command_line.yaml, line") != std::string::npos);
}

TEST_CASE("every command of the specification is registered, each option bound to a field") {
  CLI::App app;
  // Registration throws InternalError for an option left unbound or bound
  // without being specified, so it passing is the check of every binding.
  REQUIRE_NOTHROW(register_commands(app));
  std::set<std::string> registered;
  for (const CLI::App* command : app.get_subcommands({})) registered.insert(command->get_name());
  std::set<std::string> specified;
  for (const CommandSpec& c : command_line_spec()) specified.insert(c.name);
  CHECK(registered == specified);
  for (const CommandSpec& c : command_line_spec()) {
    const CLI::App* command = app.get_subcommand(c.name);
    for (const OptionSpec& o : c.options) {
      INFO(c.name << " " << o.name);
      const CLI::Option* option = command->get_option_no_throw(o.name);
      REQUIRE(option != nullptr);
      CHECK(option->get_description() == o.help);
      CHECK(option->get_required() == o.required);
    }
  }
}

}  // namespace
}  // namespace kinsynth::cli
