// Every subcommand registers itself on the application; main() only parses
// and reports errors.
#pragma once

namespace CLI {
class App;
}

namespace kinsynth::cli {

void register_show(CLI::App& app);
void register_fk(CLI::App& app);
void register_complete(CLI::App& app);
void register_analyze(CLI::App& app);
void register_plan(CLI::App& app);
void register_simulate(CLI::App& app);
void register_identify_axes(CLI::App& app);
void register_identify(CLI::App& app);
void register_synthesize(CLI::App& app);
void register_generate(CLI::App& app);
void register_derive(CLI::App& app);
void register_study(CLI::App& app);
void register_demo(CLI::App& app);
void register_export(CLI::App& app);

// All of the above, in the order --help lists them.
void register_commands(CLI::App& app);

}  // namespace kinsynth::cli
