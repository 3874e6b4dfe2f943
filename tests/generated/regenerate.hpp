// Regenerates the reference robots' code into a scratch directory with the
// same script as the update-generated target, so the tests compare exactly
// what that target would write.
#pragma once

#include <filesystem>
#include <string>

#include "support/shell_command.hpp"

namespace kinsynth::testing {

// A fresh, empty directory under the test's scratch area.
inline std::filesystem::path fresh_scratch_directory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(KINSYNTH_SCRATCH_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline CommandResult regenerate_reference_models(const std::filesystem::path& out_dir) {
  return run_command(shell_quote(KINSYNTH_CMAKE_COMMAND) + " -DKINSYNTH=" + shell_quote(KINSYNTH_EXECUTABLE) +
                     " -DROBOTS_DIR=" + shell_quote(KINSYNTH_ROBOTS_DIR) + " -DOUT_DIR=" +
                     shell_quote(out_dir.string()) + " -P " + shell_quote(KINSYNTH_REGENERATE_SCRIPT));
}

// `diff -u -r` of two directories, ignoring the hand-written README.
inline CommandResult diff_directories(const std::filesystem::path& expected, const std::filesystem::path& actual) {
  return run_command("diff -u -r -x README.md " + shell_quote(expected.string()) + " " +
                     shell_quote(actual.string()));
}

}  // namespace kinsynth::testing
