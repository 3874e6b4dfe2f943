#include "cli/commands.hpp"

#include <CLI/CLI.hpp>

namespace kinsynth::cli {

void register_commands(CLI::App& app) {
  register_demo(app);
  register_show(app);
  register_fk(app);
  register_complete(app);
  register_analyze(app);
  register_synthesize(app);
  register_plan(app);
  register_derive(app);
  register_study(app);
  register_simulate(app);
  register_identify_axes(app);
  register_identify(app);
  register_generate(app);
  register_export(app);
}

}  // namespace kinsynth::cli
