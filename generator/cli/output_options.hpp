// The output options several commands share (--json, --report DIR,
// --force), registered with one wording everywhere.
#pragma once

#include <string>
#include <string_view>

namespace CLI {
class App;
}

namespace kinsynth::cli {

// --json: the report as one JSON object on stdout (schemas in docs/).
void add_json_flag(CLI::App& command, bool& json);

// --report DIR: an HTML report whose plots show `plots`, and its JSON.
void add_report_option(CLI::App& command, std::string& directory, std::string_view plots);

// --force: replace `what` (e.g. "existing output files") when it exists.
void add_force_flag(CLI::App& command, bool& force, std::string_view what = "existing output files");

}  // namespace kinsynth::cli
