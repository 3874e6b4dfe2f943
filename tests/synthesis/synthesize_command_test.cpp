// `kinsynth synthesize` run as a user runs it: its output is a model file the
// other subcommands take, JSON is well formed enough to carry the proof, and
// bad input exits non-zero with a message naming the offending value.
#include <doctest/doctest.h>

#include <string>

#include "parse/parser.hpp"
#include "model/notation.hpp"
#include "support/shell_command.hpp"

using namespace kinsynth;
using kinsynth::testing::run_command;
using kinsynth::testing::shell_quote;

namespace {

testing::CommandResult kinsynth_tool(const std::string& args) {
  return run_command(shell_quote(KINSYNTH_TOOL) + " " + args);
}

}  // namespace

TEST_CASE("the synthesized model is a model file that the tool reads back") {
  const auto r = kinsynth_tool("synthesize puma560 --measure position 2>&1");
  REQUIRE(r.exit_status == 0);
  CHECK(r.output.find("# proof: 25 parameters = rank 25 of the reduced model") != std::string::npos);
  CHECK(r.output.find("complete and irreducible") != std::string::npos);
  const Model reduced = parse_model(r.output, "synthesized.kin");
  CHECK(reduced.free_parameters().size() == 25);
  // Synthesizing the reduced model again changes nothing: it is irreducible.
  const std::string path = std::string(KINSYNTH_SCRATCH_DIR) + "/puma560_position.kin";
  REQUIRE(run_command("mkdir -p " + shell_quote(KINSYNTH_SCRATCH_DIR) + " && " + shell_quote(KINSYNTH_TOOL) +
                      " synthesize puma560 --measure position > " + shell_quote(path))
              .exit_status == 0);
  const auto again = kinsynth_tool("synthesize " + shell_quote(path) + " --measure position --method columns 2>&1");
  REQUIRE(again.exit_status == 0);
  CHECK(format_chain(parse_model(again.output, "again.kin")) == format_chain(reduced));
}

TEST_CASE("--json carries the model and the proof") {
  const auto r = kinsynth_tool("synthesize planar2r --method columns --strategy BJL --json 2>&1");
  REQUIRE(r.exit_status == 0);
  CHECK(r.output.find("\"chain\": \"[Tx Ty Tz Rx Ry Rz]_0 Rz(q1)° [Tx Rx Ry]_1 Rz(q2) [Tx Ty Rx Ry]_2\"") !=
        std::string::npos);
  CHECK(r.output.find("\"holds\": true") != std::string::npos);
  CHECK(r.output.find("\"strategy\": \"BJL\"") != std::string::npos);
}

TEST_CASE("bad input exits non-zero with the offending value") {
  const std::pair<const char*, const char*> cases[] = {
      {"synthesize puma560 --measure sideways", "unknown measurement 'sideways'"},
      {"synthesize puma560 --method guess", "unknown method 'guess'"},
      {"synthesize puma560 --method columns --strategy BQ", "unknown letter 'Q' at position 2"},
      {"synthesize puma560 --method rules --strategy BJL", "applies to --method columns only"},
      {"synthesize puma560 --method columns --strategy Base", "relative measurement"},
      {"synthesize puma560 --samples 5", "too few samples"},
      {"synthesize puma560 --tool-point 1,2", "--tool-point"},
  };
  for (const auto& [args, message] : cases) {
    CAPTURE(args);
    const auto r = kinsynth_tool(std::string(args) + " 2>&1");
    CHECK(r.exit_status != 0);
    CHECK(r.output.find(message) != std::string::npos);
  }
}
