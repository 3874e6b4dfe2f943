// examples/cmake_consumer against an installed kinsynth: install this build
// into a scratch prefix, configure and build the example with
// find_package(kinsynth), run it, and compare its pose with the PUMA-560's
// closed-form DH kinematics. Then check that the generated code follows the
// model file and the generator: an edit or a newer kinsynth regenerates it,
// a no-op build does not.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "puma560_closed_form.hpp"
#include "support/shell_command.hpp"

namespace kinsynth::testing {
namespace {

namespace fs = std::filesystem;

const fs::path scratch = KINSYNTH_SCRATCH_DIR;
const fs::path prefix = scratch / "prefix";
const fs::path consumer_build = scratch / "build";
const fs::path model_file = scratch / "model" / "puma560.kin";
const std::string generation_message = "kinsynth: generating";

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string cmake() { return shell_quote(KINSYNTH_CMAKE_COMMAND); }

CommandResult configure_consumer(const fs::path& build_dir, const std::string& compiler) {
  const fs::path source = fs::path(KINSYNTH_SOURCE_DIR) / "examples" / "cmake_consumer";
  return run_command(cmake() + " -S " + shell_quote(source.string()) + " -B " + shell_quote(build_dir.string()) +
                     " -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=" + shell_quote(compiler) +
                     " -DCMAKE_PREFIX_PATH=" + shell_quote(prefix.string()) +
                     " -DPUMA560_MODEL=" + shell_quote(model_file.string()));
}

CommandResult build_consumer(const fs::path& build_dir = consumer_build) {
  return run_command(cmake() + " --build " + shell_quote(build_dir.string()));
}

// The example's output: "position x y z" then "rotation r00 r01 ... r22".
Puma560Pose parse_pose(const std::string& output) {
  std::istringstream in(output);
  std::string word;
  Puma560Pose pose;
  in >> word;
  REQUIRE(word == "position");
  for (int i = 0; i < 3; ++i) in >> pose.position[i];
  in >> word;
  REQUIRE(word == "rotation");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) in >> pose.rotation(r, c);
  REQUIRE(!in.fail());
  return pose;
}

// Compares the example's pose at a few configurations with the closed form.
// 1e-12 (metres, and unitless for rotation entries of magnitude <= 1): both
// sides are double evaluations of a few dozen operations on values below 1,
// so they agree to ~1e-15; a wrong parameter or tool point shows up at 1e-3.
void check_poses_against_closed_form(double tool_z) {
  const std::array<std::array<double, 6>, 3> configurations{{
      {0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
      {0.3, -0.7, 1.1, 0.4, -0.9, 2.0},
      {-2.1, 0.5, -0.4, 2.5, 1.3, -3.0},
  }};
  for (const auto& q : configurations) {
    std::string command = shell_quote((consumer_build / "print_pose").string());
    std::ostringstream args;
    args.precision(17);
    for (const double v : q) args << ' ' << v;
    const CommandResult run = run_command(command + args.str());
    INFO("print_pose" << args.str() << "\n" << run.output);
    REQUIRE(run.exit_status == 0);
    const Puma560Pose actual = parse_pose(run.output);
    const Puma560Pose expected = puma560_closed_form(q, tool_z);
    CHECK((actual.position - expected.position).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((actual.rotation - expected.rotation).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("an outside project uses the installed package to generate and run PUMA-560 code") {
  fs::remove_all(scratch);
  fs::create_directories(model_file.parent_path());
  const std::string original_model = read_text(fs::path(KINSYNTH_ROBOTS_DIR) / "puma560.kin");
  REQUIRE(original_model.find("tool 0 0 100mm") != std::string::npos);
  write_text(model_file, original_model);

  const CommandResult install = run_command(cmake() + " --install " + shell_quote(KINSYNTH_BUILD_DIR) +
                                            " --prefix " + shell_quote(prefix.string()));
  INFO("install:\n" << install.output);
  REQUIRE(install.exit_status == 0);
  REQUIRE(fs::is_regular_file(prefix / "bin" / "kinsynth"));
  // Every runtime header is installed under its in-tree include path.
  const fs::path runtime_headers = fs::path(KINSYNTH_SOURCE_DIR) / "runtime" / "include";
  REQUIRE(fs::is_directory(runtime_headers));
  for (const auto& entry : fs::recursive_directory_iterator(runtime_headers)) {
    if (!entry.is_regular_file()) continue;
    const fs::path installed = prefix / "include" / fs::relative(entry.path(), runtime_headers);
    INFO(installed.string());
    CHECK(fs::is_regular_file(installed));
  }

  const CommandResult configure = configure_consumer(consumer_build, KINSYNTH_CXX_COMPILER);
  INFO("configure:\n" << configure.output);
  REQUIRE(configure.exit_status == 0);

  const CommandResult first_build = build_consumer();
  INFO("first build:\n" << first_build.output);
  REQUIRE(first_build.exit_status == 0);
  CHECK(first_build.output.find(generation_message) != std::string::npos);
  check_poses_against_closed_form(0.1);

  // Sequential steps rather than SUBCASEs: doctest reruns the whole test case
  // for every SUBCASE, and installing and building is the slow part.
  {  // a build with nothing changed does not regenerate
    const CommandResult rebuild = build_consumer();
    INFO("rebuild:\n" << rebuild.output);
    REQUIRE(rebuild.exit_status == 0);
    CHECK(rebuild.output.find(generation_message) == std::string::npos);
  }

  {  // editing the model file regenerates the code
    std::string longer_tool = original_model;
    longer_tool.replace(longer_tool.find("tool 0 0 100mm"), 14, "tool 0 0 250mm");
    write_text(model_file, longer_tool);
    const CommandResult rebuild = build_consumer();
    INFO("rebuild:\n" << rebuild.output);
    REQUIRE(rebuild.exit_status == 0);
    CHECK(rebuild.output.find(generation_message) != std::string::npos);
    check_poses_against_closed_form(0.25);
  }

  if (!std::string(KINSYNTH_CLANG_COMPILER).empty()) {
    // The example compiles with -Werror: the generated header must also be
    // warning-free under the other compiler.
    const fs::path clang_build = scratch / "build-clang";
    const CommandResult clang_configure = configure_consumer(clang_build, KINSYNTH_CLANG_COMPILER);
    INFO("clang configure:\n" << clang_configure.output);
    REQUIRE(clang_configure.exit_status == 0);
    const CommandResult clang_build_result = build_consumer(clang_build);
    INFO("clang build:\n" << clang_build_result.output);
    CHECK(clang_build_result.exit_status == 0);
  }

  {  // a newer generator regenerates the code
    fs::last_write_time(prefix / "bin" / "kinsynth", fs::file_time_type::clock::now());
    const CommandResult rebuild = build_consumer();
    INFO("rebuild:\n" << rebuild.output);
    REQUIRE(rebuild.exit_status == 0);
    CHECK(rebuild.output.find(generation_message) != std::string::npos);
  }
}

}  // namespace
}  // namespace kinsynth::testing
