// Failures exit non-zero with a message that says what is wrong and where;
// --help works on every subcommand.
#include <doctest/doctest.h>

#include "tool_runner.hpp"

namespace kinsynth {
namespace {

struct Failure {
  std::vector<std::string> args;
  const char* message;  // must appear in the output
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST_CASE("user errors exit 1 with a message naming the problem") {
  const std::vector<Failure> failures = {
      {{"show", "no_such_robot"}, "no model file 'no_such_robot' and no built-in robot of that name"},
      {{"fk", "no_such_robot", "--q", "0"}, "built-in: planar2r"},
      {{"fk", "puma560", "--q", "1, 2"}, "6 joint values expected for puma560, got 2"},
      {{"fk", "scara", "--q", "0 0 5deg 0"}, "joint q3 takes length"},
      {{"fk", "planar2r", "--q", "0 3 furlong"}, "unknown unit 'furlong'"},
      {{"fk", "planar2r", "--q", "x 0"}, "expected a number at character 1"},
      {{"fk", "planar2r", "--q", "0 0", "--set", "Ty9=1"}, "unknown parameter 'Ty9'"},
      {{"fk", "planar2r", "--q", "0 0", "--set", "Tx1"}, "expected NAME=VALUE"},
      {{"fk", "planar2r", "--q", "0 0", "--set", "Tx1=2deg"}, "wrong unit"},
  };
  for (const Failure& f : failures) {
    std::string command = "kinsynth";
    for (const auto& a : f.args) command += " " + a;
    INFO(command);
    const auto result = testing::run_kinsynth(f.args);
    INFO(result.output);
    CHECK(result.exit_status == 1);
    CHECK(contains(result.output, f.message));
  }
}

TEST_CASE("a malformed model file is reported as file:line:column") {
  const auto path = testing::write_scratch_file("bad_number.kin", "robot r\nchain Rz(q1) [Tx]_1\nTx1 = 1.2.3\n");
  for (const std::string command : {"show", "fk"}) {
    INFO("kinsynth " << command);
    std::vector<std::string> args = {command, path.string()};
    if (command == "fk") args.insert(args.end(), {"--q", "0"});
    const auto result = testing::run_kinsynth(args);
    INFO(result.output);
    CHECK(result.exit_status == 1);
    CHECK(contains(result.output, path.string() + ":3:7: error: bad number '1.2.3'"));
  }
}

TEST_CASE("command-line misuse exits non-zero and points to --help") {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {}, {"fk"}, {"fk", "puma560"}, {"show"}, {"show", "puma560", "--no-such-option"}}) {
    const auto result = testing::run_kinsynth(args);
    INFO(result.output);
    CHECK(result.exit_status != 0);
    CHECK(contains(result.output, "--help"));
  }
}

TEST_CASE("--help on the tool and on each subcommand exits 0") {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"show", "--help"}, {"fk", "--help"}, {"demo", "--help"}}) {
    const auto result = testing::run_kinsynth(args);
    INFO(result.output);
    CHECK(result.exit_status == 0);
    CHECK(contains(result.output, "Usage"));
  }
}

TEST_CASE("--version prints the version of project() in CMakeLists.txt") {
  const auto result = testing::run_kinsynth({"--version"});
  CHECK(result.exit_status == 0);
  CHECK(result.output == std::string("kinsynth ") + KINSYNTH_PROJECT_VERSION + "\n");
}

TEST_CASE("demo runs and shows the PUMA-560 model and a pose") {
  const auto result = testing::run_kinsynth({"demo"});
  CHECK(result.exit_status == 0);
  CHECK(contains(result.output, "PUMA-560"));
  CHECK(contains(result.output, "transform:"));
}

}  // namespace
}  // namespace kinsynth
