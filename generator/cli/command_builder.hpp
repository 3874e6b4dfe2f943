// Declares one command of the command-line specification (command_spec.hpp)
// on a CLI11 app. The command's code binds every option the specification
// lists for it to a field, then says what runs; the option's kind follows
// from the field (a bool is a flag, a vector a repeatable option), its help
// and checks from the specification.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "cli/command_spec.hpp"

namespace CLI {
class App;
}

namespace kinsynth::cli {

using OptionField = std::variant<std::string*, std::vector<std::string>*, bool*, int*, std::uint64_t*, double*>;

class CommandBuilder {
 public:
  // Throws InternalError when the specification has no command `name`.
  CommandBuilder(CLI::App& app, std::string_view name);

  // Binds options by their names ("--out", "MODEL"). Throws InternalError
  // for a name the command's specification lacks or one bound twice.
  CommandBuilder& bind(std::initializer_list<std::pair<std::string_view, OptionField>> fields);

  // Adds the command with its options in the specification's order, `work`
  // as what it runs. Throws InternalError naming an option left unbound.
  void run(std::function<void()> work);

 private:
  CLI::App& app_;
  const CommandSpec& spec_;
  std::vector<std::pair<std::string, OptionField>> fields_;
};

// The one way a command is assembled: its options, bound by `bind`, live as
// long as the command; `run` gets them once the command line is parsed.
template <class Options>
void add_command(CLI::App& app, std::string_view name, void (*bind)(CommandBuilder&, Options&),
                 void (*run)(const Options&)) {
  auto options = std::make_shared<Options>();
  CommandBuilder command(app, name);
  bind(command, *options);
  command.run([options, run] { run(*options); });
}

}  // namespace kinsynth::cli
