// kinsynth_add_model() called wrongly stops the configuration with a
// message that names the target and the offending value, and a correct
// call in the same project configures.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "support/shell_command.hpp"

namespace kinsynth::testing {
namespace {

CommandResult configure_misuse(const std::string& misuse) {
  const std::filesystem::path build = std::filesystem::path(KINSYNTH_SCRATCH_DIR) / misuse;
  std::filesystem::remove_all(build);
  return run_command(shell_quote(KINSYNTH_CMAKE_COMMAND) + " -S " +
                     shell_quote(std::string(KINSYNTH_SOURCE_DIR) + "/tests/package/misuse_project") + " -B " +
                     shell_quote(build.string()) + " -DKINSYNTH_SOURCE_DIR=" + shell_quote(KINSYNTH_SOURCE_DIR) +
                     " -DMISUSE=" + misuse);
}

// CMake wraps long messages and indents the continuation lines.
std::string collapse_whitespace(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool blank = c == ' ' || c == '\n' || c == '\t';
    if (!blank)
      out += c;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  return out;
}

void check_rejected(const std::string& misuse, const std::string& expected_message) {
  const CommandResult result = configure_misuse(misuse);
  INFO(misuse << ":\n" << result.output);
  CHECK(result.exit_status != 0);
  const std::string message = collapse_whitespace(result.output);
  CHECK(message.find("kinsynth_add_model(arm)") != std::string::npos);
  CHECK(message.find(expected_message) != std::string::npos);
}

TEST_CASE("a correct call configures") {
  for (const char* call : {"none", "all_options"}) {
    const CommandResult result = configure_misuse(call);
    INFO(call << ": " << result.output);
    CHECK(result.exit_status == 0);
  }
}

TEST_CASE("wrong calls of kinsynth_add_model name the mistake") {
  check_rejected("unknown_measure",
                 "MEASURE must be position, pose, relative-position or relative-pose, got 'velocity'");
  check_rejected("missing_measure", "MEASURE position|pose|relative-position|relative-pose is required");
  check_rejected("missing_model_file", "no_such_robot.kin' does not exist");
  check_rejected("name_not_identifier", "NAME 'planar-2r' is not a C++ identifier");
  check_rejected("stem_not_identifier", "the model file's stem 'planar-2r' is not a C++ identifier; give NAME");
  check_rejected("strategy_as_written", "METHOD and STRATEGY choose how the model is synthesised; they do not go with AS_WRITTEN");
  check_rejected("unexpected_argument", "unexpected arguments: SPEED;fast");
  check_rejected("method_as_written", "they do not go with AS_WRITTEN");
  check_rejected("unknown_method", "METHOD must be rules or columns, got 'guess'");
  check_rejected("bad_tool_point", "TOOL_POINT must be x,y,z");
  check_rejected("bad_seed", "SEED must be a non-negative integer, got '-3'");
  check_rejected("no_generator", "call find_package(kinsynth) first");
}

}  // namespace
}  // namespace kinsynth::testing
