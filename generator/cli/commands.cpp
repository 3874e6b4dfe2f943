#include "cli/commands.hpp"

#include <CLI/CLI.hpp>

namespace kinsynth::cli {

void register_commands(CLI::App& app) {
  register_demo(app);
  register_show(app);
  register_fk(app);
}

}  // namespace kinsynth::cli
