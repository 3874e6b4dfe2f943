// Runs the built kinsynth binary with arguments, as a user would.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "support/shell_command.hpp"

namespace kinsynth::testing {

// `kinsynth ARGS...`, each argument quoted for the shell.
CommandResult run_kinsynth(const std::vector<std::string>& args);

// Writes `text` to a file in the test's scratch directory and returns its path.
std::filesystem::path write_scratch_file(const std::string& name, const std::string& text);

}  // namespace kinsynth::testing
