#include "tool_runner.hpp"

#include <fstream>

namespace kinsynth::testing {

CommandResult run_kinsynth(const std::vector<std::string>& args) {
  std::string command = shell_quote(KINSYNTH_TOOL);
  for (const std::string& a : args) command += " " + shell_quote(a);
  return run_command(command);
}

std::filesystem::path write_scratch_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir(KINSYNTH_CLI_SCRATCH_DIR);
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace kinsynth::testing
