#include "support/shell_command.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>

#include <sys/wait.h>

namespace kinsynth::testing {

CommandResult run_command(const std::string& command) {
  const std::string with_stderr = "( " + command + " ) 2>&1";
  FILE* pipe = ::popen(with_stderr.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot start: " + command);
  CommandResult result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  if (status != -1 && WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  return result;
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'')
      quoted += "'\\''";  // close the quote, an escaped quote, reopen
    else
      quoted += c;
  }
  return quoted + "'";
}

}  // namespace kinsynth::testing
