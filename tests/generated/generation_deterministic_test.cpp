// The generator must write byte-identical output on every run: GiNaC orders
// terms by internal hashes that may differ between processes, so two
// separate runs are compared, not two calls in one process.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "regenerate.hpp"

namespace kinsynth::testing {
namespace {

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_CASE("two generator runs write the same bytes") {
  const std::filesystem::path first = fresh_scratch_directory("first_run");
  const std::filesystem::path second = fresh_scratch_directory("second_run");
  for (const std::filesystem::path& dir : {first, second}) {
    const CommandResult run = regenerate_reference_models(dir);
    INFO(run.output);
    REQUIRE(run.exit_status == 0);
  }

  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(first)) {
    const std::filesystem::path other = second / entry.path().filename();
    INFO(entry.path().filename().string());
    REQUIRE(std::filesystem::exists(other));
    CHECK(file_bytes(entry.path()) == file_bytes(other));
    ++compared;
  }
  // Five robots, two measurement types: an empty run must not pass.
  CHECK(compared >= 10);
  CHECK(diff_directories(first, second).exit_status == 0);
}

}  // namespace
}  // namespace kinsynth::testing
