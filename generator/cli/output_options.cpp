#include "cli/output_options.hpp"

#include <CLI/CLI.hpp>

namespace kinsynth::cli {

void add_json_flag(CLI::App& command, bool& json) {
  command.add_flag("--json", json, "print the result as one JSON object (schemas: docs/)");
}

void add_report_option(CLI::App& command, std::string& directory, std::string_view plots) {
  command.add_option("--report", directory,
                     "also write an HTML report with plots (" + std::string(plots) + ") and its JSON into this directory");
}

void add_force_flag(CLI::App& command, bool& force, std::string_view what) {
  command.add_flag("--force", force, "replace " + std::string(what));
}

}  // namespace kinsynth::cli
