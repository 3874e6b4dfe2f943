// kinsynth show prints a model file: parsing its output gives back the
// model the library reads from the reference file.
#include <doctest/doctest.h>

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

}  // namespace
}  // namespace kinsynth
