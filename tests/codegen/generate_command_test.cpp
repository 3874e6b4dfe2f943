// The generate command: the same input gives byte-identical output in
// separate processes (GiNaC's term order may differ between runs; the
// output must not), and it never overwrites a file it did not write.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "codegen/generate_code.hpp"
#include "parse/parser.hpp"
#include "support/shell_command.hpp"

namespace kinsynth {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::shell_quote;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(KINSYNTH_SCRATCH_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

testing::CommandResult generate(const std::string& model, const std::string& measure, const std::string& name,
                                const fs::path& out, const std::string& extra = "") {
  return run_command(shell_quote(KINSYNTH_EXECUTABLE) + " generate " + shell_quote(model) + " --measure " + measure +
                     " --name " + name + " --out " + shell_quote(out.string()) + extra);
}

TEST_CASE("two runs in separate processes write identical bytes") {
  const fs::path first = scratch("first");
  const fs::path second = scratch("second");
  for (const char* robot : {"planar2r", "scara", "puma560", "stanford", "arm7"}) {
    for (const char* measure : {"position", "pose"}) {
      const std::string model = std::string(KINSYNTH_ROBOTS_DIR) + "/" + robot + ".kin";
      CAPTURE(robot);
      CAPTURE(measure);
      REQUIRE(generate(model, measure, robot, first).exit_status == 0);
      REQUIRE(generate(model, measure, robot, second).exit_status == 0);
      const std::string a = read_file(first / (std::string(robot) + ".hpp"));
      CHECK(!a.empty());
      CHECK(a == read_file(second / (std::string(robot) + ".hpp")));
    }
  }
}

TEST_CASE("generate_code is a pure function with a preamble and no timestamp") {
  const Model model = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin");
  const auto a = generate_code(model, Measurement::Position, {"puma560", "kinsynth generate puma560.kin"});
  const auto b = generate_code(model, Measurement::Position, {"puma560", "kinsynth generate puma560.kin"});
  REQUIRE(a.size() == 1);
  CHECK(a[0].name == "puma560.hpp");
  CHECK(a[0].contents == b[0].contents);
  CHECK(a[0].contents.rfind(generated_marker, 0) == 0);
  CHECK(a[0].contents.find("DO NOT EDIT") != std::string::npos);
  CHECK(a[0].contents.find("kinsynth generate puma560.kin") != std::string::npos);
  CHECK(a[0].contents.find("namespace kinsynth::generated::puma560") != std::string::npos);
}

// A relative rig's header carries the measuring frame (mTx .. mRz last),
// and says that its values are in the instrument's frame, not the base's.
TEST_CASE("a relative rig's header names the rig and the instrument's frame") {
  const fs::path out = scratch("relative");
  const std::string model = std::string(KINSYNTH_ROBOTS_DIR) + "/scara.kin";
  for (const char* measure : {"relative-pose", "relative-position"}) {
    CAPTURE(measure);
    REQUIRE(generate(model, measure, "scara_relative", out, " --force").exit_status == 0);
    const std::string header = read_file(out / "scara_relative.hpp");
    CHECK(header.find("(" + std::string(measure) + " measurements)") != std::string::npos);
    CHECK(header.find("for " + std::string(measure) + " measurements:") != std::string::npos);
    CHECK(header.find("in the instrument's frame") != std::string::npos);
    CHECK(header.find("register_measuring_frame") != std::string::npos);
    const auto first = header.find("\"mTx\"");
    CHECK(first != std::string::npos);
    CHECK(header.find("\"mRz\"", first) != std::string::npos);
  }
  REQUIRE(generate(model, "pose", "scara_absolute", out).exit_status == 0);
  const std::string absolute = read_file(out / "scara_absolute.hpp");
  CHECK(absolute.find("(pose measurements)") != std::string::npos);
  CHECK(absolute.find("instrument") == std::string::npos);
}


// A model file does not record the rig it was synthesised for, and
// --measure defaults to pose: the command says what it wrote for, with the
// header's own measurement size and parameter count.
TEST_CASE("generate says which measurements and how many parameters the header is for") {
  const fs::path out = scratch("announced");
  const std::string model = std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin";
  const auto header_constant = [](const std::string& header, const std::string& name) {
    const auto at = header.find("inline constexpr int " + name + " = ");
    REQUIRE(at != std::string::npos);
    return std::stoi(header.substr(at + name.size() + 24));
  };
  const testing::CommandResult position = generate(model, "position", "announced_position", out);
  REQUIRE(position.exit_status == 0);
  const std::string position_header = read_file(out / "announced_position.hpp");
  CHECK(header_constant(position_header, "measurement_size") == 3);
  CHECK(position.output.find("for position measurements (3 values per pose: the tool point), " +
                             std::to_string(header_constant(position_header, "parameter_count")) +
                             " parameters") != std::string::npos);
  const testing::CommandResult by_default =
      run_command(shell_quote(KINSYNTH_EXECUTABLE) + " generate " + shell_quote(model) +
                  " --name announced_pose --out " + shell_quote(out.string()));
  REQUIRE(by_default.exit_status == 0);
  const std::string pose_header = read_file(out / "announced_pose.hpp");
  CHECK(header_constant(pose_header, "measurement_size") == 6);
  CHECK(by_default.output.find("for pose measurements (6 values per pose: the tool point and the rotation vector), " +
                               std::to_string(header_constant(pose_header, "parameter_count")) +
                               " parameters") != std::string::npos);
}
TEST_CASE("a file kinsynth did not write is not overwritten without --force") {
  const fs::path dir = scratch("overwrite");
  const fs::path target = dir / "puma560.hpp";
  std::ofstream(target) << "// my own code\n";
  const auto refused = generate("puma560", "position", "puma560", dir);
  CHECK(refused.exit_status != 0);
  CHECK(refused.output.find("refusing to overwrite") != std::string::npos);
  CHECK(read_file(target) == "// my own code\n");
  // A file it wrote itself is replaced freely.
  REQUIRE(generate("puma560", "position", "puma560", dir, " --force").exit_status == 0);
  CHECK(read_file(target).rfind(generated_marker, 0) == 0);
  CHECK(generate("puma560", "pose", "puma560", dir).exit_status == 0);
}

TEST_CASE("bad arguments are clear errors") {
  const fs::path dir = scratch("bad");
  const auto bad_name = generate("puma560", "position", "9lives", dir);
  CHECK(bad_name.exit_status != 0);
  CHECK(bad_name.output.find("'9lives'") != std::string::npos);
  const auto bad_measure = generate("puma560", "velocity", "p", dir);
  CHECK(bad_measure.exit_status != 0);
  CHECK(bad_measure.output.find("velocity") != std::string::npos);
  const auto bad_model = generate("no_such_robot", "position", "p", dir);
  CHECK(bad_model.exit_status != 0);
  CHECK(bad_model.output.find("no_such_robot") != std::string::npos);
}

}  // namespace
}  // namespace kinsynth
