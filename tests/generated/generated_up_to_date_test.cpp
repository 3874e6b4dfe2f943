// The checked-in generated/ must equal what the current generator writes;
// when it does not, the failure shows the unified diff and the command that
// brings generated/ up to date.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "regenerate.hpp"

namespace kinsynth::testing {
namespace {

const std::filesystem::path checked_in_dir = std::filesystem::path(KINSYNTH_SOURCE_DIR) / "generated";

TEST_CASE("generated/ is what the current generator writes") {
  const std::filesystem::path fresh = fresh_scratch_directory("up_to_date");
  {
    const CommandResult generation = regenerate_reference_models(fresh);
    INFO(generation.output);
    REQUIRE(generation.exit_status == 0);
  }

  const CommandResult diff = diff_directories(checked_in_dir, fresh);
  const std::string update_command =
      "cmake --build " + std::string(KINSYNTH_BUILD_DIR) + " --target update-generated";
  INFO("generated/ is stale; update it with\n    " << update_command << "\n" << diff.output);
  CHECK(diff.exit_status == 0);
}

TEST_CASE("generated/ holds a header for every reference robot and measurement") {
  // Guards against an empty or partial generated/ that the diff above would
  // also report, but with a less direct message.
  for (const char* robot : {"planar2r", "scara", "puma560", "stanford", "arm7"}) {
    for (const char* measure : {"position", "pose"}) {
      const std::filesystem::path header = checked_in_dir / (std::string(robot) + "_" + measure + ".hpp");
      INFO(header.string());
      CHECK(std::filesystem::is_regular_file(header));
    }
  }
}

}  // namespace
}  // namespace kinsynth::testing
