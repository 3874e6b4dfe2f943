// Every subcommand registers itself on the application; main() only parses
// and reports errors.
#pragma once

namespace CLI {
class App;
}

namespace kinsynth::cli {

void register_show(CLI::App& app);
void register_fk(CLI::App& app);
void register_demo(CLI::App& app);

// All of the above, in the order --help lists them.
void register_commands(CLI::App& app);

}  // namespace kinsynth::cli
