// The text of command_line.yaml, compiled in so that the tool needs no data
// files at run time.
#pragma once

#include <string_view>

namespace kinsynth::cli {

std::string_view command_line_text();

}  // namespace kinsynth::cli
