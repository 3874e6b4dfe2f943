// Writing files a user asked for without destroying ones they already have.
#pragma once

#include <filesystem>
#include <string>

namespace kinsynth::cli {

// Writes `text` to `path`. An existing file is replaced only with `force`;
// otherwise CommandError names the file and the flag that allows it.
void write_output_file(const std::filesystem::path& path, const std::string& text, bool force);

}  // namespace kinsynth::cli
