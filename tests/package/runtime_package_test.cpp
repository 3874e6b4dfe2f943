// The installed package from a consumer's side: a project that links
// kinsynth::runtime builds and runs against an install prefix, and a
// consumer without Eigen is stopped at find_package(kinsynth) with a message
// that names Eigen, not later at a missing header.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "support/shell_command.hpp"

namespace kinsynth::testing {
namespace {

namespace fs = std::filesystem;

const fs::path scratch = KINSYNTH_SCRATCH_DIR;
const fs::path prefix = scratch / "prefix";
const fs::path project_source = fs::path(KINSYNTH_SOURCE_DIR) / "tests" / "package" / "runtime_project";

std::string cmake() { return shell_quote(KINSYNTH_CMAKE_COMMAND); }

CommandResult configure(const fs::path& build_dir, const std::string& extra_options) {
  return run_command(cmake() + " -G " + shell_quote(KINSYNTH_CMAKE_GENERATOR) + " -S " +
                     shell_quote(project_source.string()) + " -B " +
                     shell_quote(build_dir.string()) + " -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=" +
                     shell_quote(KINSYNTH_CXX_COMPILER) + " -DCMAKE_PREFIX_PATH=" + shell_quote(prefix.string()) +
                     extra_options);
}

TEST_CASE("the installed kinsynth::runtime target builds a consumer, and Eigen is required") {
  fs::remove_all(scratch);
  const CommandResult install = run_command(cmake() + " --install " + shell_quote(KINSYNTH_BUILD_DIR) +
                                            " --prefix " + shell_quote(prefix.string()));
  INFO("install:\n" << install.output);
  REQUIRE(install.exit_status == 0);
  REQUIRE(fs::is_regular_file(prefix / "lib" / "cmake" / "kinsynth" / "kinsynthTargets.cmake"));

  {  // with Eigen (found where the system keeps it)
    const fs::path build = scratch / "with-eigen";
    const CommandResult configured = configure(build, "");
    INFO("configure:\n" << configured.output);
    REQUIRE(configured.exit_status == 0);
    const CommandResult built = run_command(cmake() + " --build " + shell_quote(build.string()));
    INFO("build:\n" << built.output);
    REQUIRE(built.exit_status == 0);
    const CommandResult run = run_command(shell_quote((build / "rank_of_dependent_columns").string()));
    INFO("run:\n" << run.output);
    CHECK(run.exit_status == 0);
    CHECK(run.output == "rank 2\n");
  }

  {  // without Eigen: only the install prefix is searched, so Eigen3 is not
     // found (the build tool, otherwise looked up on the system paths, is named)
    const fs::path build = scratch / "without-eigen";
    const CommandResult configured =
        configure(build,
                  " -DCMAKE_FIND_USE_CMAKE_SYSTEM_PATH=FALSE -DCMAKE_FIND_USE_SYSTEM_ENVIRONMENT_PATH=FALSE"
                  " -DCMAKE_FIND_USE_CMAKE_ENVIRONMENT_PATH=FALSE -DCMAKE_FIND_USE_PACKAGE_REGISTRY=FALSE"
                  " -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=FALSE -DCMAKE_MAKE_PROGRAM=" +
                      shell_quote(KINSYNTH_MAKE_PROGRAM));
    INFO("configure:\n" << configured.output);
    CHECK(configured.exit_status != 0);
    CHECK(configured.output.find("Eigen3") != std::string::npos);
    CHECK(configured.output.find("find_dependency") != std::string::npos);
    // Stopped at find_package(kinsynth), so the project never got to its targets.
    CHECK(configured.output.find("kinsynth::runtime does not link") == std::string::npos);
    CHECK(!fs::exists(build / "Makefile"));
    CHECK(!fs::exists(build / "build.ninja"));
  }
}

}  // namespace
}  // namespace kinsynth::testing
