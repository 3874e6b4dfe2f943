// Runs a shell command for tests that drive external tools (cmake, diff,
// the installed kinsynth) and need their exit status and output.
#pragma once

#include <string>

namespace kinsynth::testing {

struct CommandResult {
  int exit_status = -1;  // the command's exit code; -1 when it did not exit normally
  std::string output;    // stdout and stderr, interleaved as written
};

CommandResult run_command(const std::string& command);

// Wraps a path in single quotes for /bin/sh, so paths with blanks survive.
std::string shell_quote(const std::string& text);

}  // namespace kinsynth::testing
