// kinsynth show prints a model file: parsing its output gives back the
// model the library reads from the reference file.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "parse/parser.hpp"
#include "tool_runner.hpp"

namespace kinsynth {
namespace {

const std::vector<std::string> reference_robots = {"planar2r", "scara", "puma560", "stanford", "arm7"};

std::string robot_file(const std::string& name) { return std::string(KINSYNTH_ROBOTS_DIR) + "/" + name + ".kin"; }

TEST_CASE("show on every reference robot, by built-in name and by file, prints the model back") {
  for (const std::string& robot : reference_robots) {
    const Model expected = load_model(robot_file(robot));
    for (const std::string& argument : {robot, robot_file(robot)}) {
      INFO("kinsynth show " << argument);
      const auto result = testing::run_kinsynth({"show", argument});
      CHECK(result.exit_status == 0);
      INFO(result.output);
      CHECK(parse_model(result.output, "<show output>") == expected);
    }
  }
}

TEST_CASE("show lists the joints and the parameters by role") {
  const auto result = testing::run_kinsynth({"show", "scara"});
  REQUIRE(result.exit_status == 0);
  INFO(result.output);
  // scara: [Tz]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2 Tz(q3) Rz(q4)
  CHECK(result.output.find("# T = [Tz]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2 Tz(q3) Rz(q4)") != std::string::npos);
  CHECK(result.output.find("base parameters (1)") != std::string::npos);
  CHECK(result.output.find("link parameters (2)") != std::string::npos);
  CHECK(result.output.find("joint offset parameters (4)") != std::string::npos);
  CHECK(result.output.find("tool parameters (0)") != std::string::npos);
  CHECK(result.output.find("q3     prismatic") != std::string::npos);
}

TEST_CASE("show keeps the fixed marks of a model file") {
  const auto path = testing::write_scratch_file("fixed.kin", "chain [Tx Ty^o]_0 Rz(q1)\xC2\xB0 [Tx]_1\nTx1 = 2\n");
  const auto result = testing::run_kinsynth({"show", path.string()});
  REQUIRE(result.exit_status == 0);
  CHECK(result.output.find("[Tx Ty\xC2\xB0]_0 Rz(q1)\xC2\xB0 [Tx]_1") != std::string::npos);
  CHECK(parse_model(result.output) == load_model(path));
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_CASE("show, complete and synthesize write their model file with --out, and keep an existing one") {
  const std::filesystem::path dir = testing::write_scratch_file("out_option.txt", "").parent_path();
  const std::vector<std::vector<std::string>> commands = {
      {"show", "scara"}, {"complete", "scara"}, {"synthesize", "scara", "--measure", "position"}};
  for (const auto& command : commands) {
    INFO("kinsynth " << command[0]);
    const auto printed = testing::run_kinsynth(command);
    REQUIRE(printed.exit_status == 0);
    const std::filesystem::path out = dir / (command[0] + ".kin");
    std::filesystem::remove(out);
    auto with_out = command;
    with_out.insert(with_out.end(), {"--out", out.string()});
    const auto written = testing::run_kinsynth(with_out);
    REQUIRE(written.exit_status == 0);
    CHECK(written.output.find("wrote ") != std::string::npos);
    CHECK(parse_model(file_text(out), "<file>") == parse_model(printed.output, "<stdout>"));
    // A second run leaves the file alone unless --force says otherwise.
    std::ofstream(out) << "# mine\n";
    const auto refused = testing::run_kinsynth(with_out);
    CHECK(refused.exit_status != 0);
    CHECK(refused.output.find("exists; pass --force to replace it") != std::string::npos);
    CHECK(file_text(out) == "# mine\n");
    with_out.push_back("--force");
    CHECK(testing::run_kinsynth(with_out).exit_status == 0);
    CHECK(file_text(out) != "# mine\n");
  }
}

}  // namespace
}  // namespace kinsynth
