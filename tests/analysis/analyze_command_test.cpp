// kinsynth analyze and kinsynth complete, run as a user runs them: text and
// JSON results, and a clear message with a non-zero exit for bad input.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "support/shell_command.hpp"

using namespace kinsynth::testing;

namespace {

CommandResult run_tool(const std::string& arguments) {
  return run_command(shell_quote(KINSYNTH_TOOL) + " " + arguments + " 2>&1");
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The JSON output checked by an independent parser (Python's json module,
// part of the base system): valid JSON and the fields the issue asks for.
CommandResult json_query(const std::string& arguments, const std::string& python_expression) {
  return run_command(shell_quote(KINSYNTH_TOOL) + " " + arguments +
                     " | python3 -c 'import json,sys; d=json.load(sys.stdin); print(" + python_expression + ")'");
}

std::filesystem::path scratch_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = KINSYNTH_ANALYSIS_SCRATCH_DIR;
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("analyze prints the rank, the closed form, the gap and the paper's relation") {
  const CommandResult r = run_tool("analyze planar2r");
  CHECK(r.exit_status == 0);
  CHECK(has(r.output, "rank: 14 of 20 parameters identifiable"));
  CHECK(has(r.output, "N = 6 + 4r + 2p"));
  CHECK(has(r.output, "rank 14 agrees with the closed form"));
  CHECK(has(r.output, "gap"));
  CHECK(has(r.output, "dq2 = Rz0 - 0.25*Ty1"));
  CHECK(has(r.output, "{Tz0 Tz1 Tz2}"));
}

TEST_CASE("analyze --json: valid JSON with rank, formula, classes, groups and relations") {
  const CommandResult r = json_query(
      "analyze puma560 --measure position --json",
      R"(d["rank"], d["parameter_count"], d["formula"]["name"], d["formula"]["value"], d["formula"]["s"], )"
      R"(len(d["singular_values"]), sorted(p["name"] for p in d["parameters"] if p["class"]=="non-identifiable"), )"
      R"(all(p["group"] is not None for p in d["parameters"] if p["class"]=="semi-identifiable"), )"
      R"(len(d["relations"]) > 0)");
  CHECK(r.exit_status == 0);
  // The tool point (0, 0, 0.1) lies on axis 6, so the rotations about that
  // axis move nothing the rig sees: dq6, Rz6 (block 6 is nominally the
  // identity) and Rz5 (after Rx5 = -90 deg its z axis is axis 6). Their three
  // zero columns leave 45 singular values; 25 = N_p of eq. (20) with s = 1.
  CHECK(r.output == "25 48 N_p 25 1 45 ['Rz5', 'Rz6', 'dq6'] True True\n");
  const CommandResult off = json_query("analyze puma560 --measure relative-position --tool-point 0.05,0.02,0.1 --json",
                                       R"(d["rank"], d["measuring_frame"]["rank"], d["formula"]["value"])");
  CHECK(off.output == "21 6 21\n");
}

TEST_CASE("complete prints a model file that analyses to the same rank as written") {
  const CommandResult c = run_tool("complete puma560");
  REQUIRE(c.exit_status == 0);
  CHECK(has(c.output, "chain [Tx Ty Tz Rx Ry Rz]_0 Rz(q1) [Tx Ty Tz Rx Ry Rz]_1"));
  const auto path = scratch_file("puma560_complete.kin", c.output);
  const CommandResult a = run_tool("analyze " + shell_quote(path.string()) + " --as-written --measure position");
  CHECK(has(a.output, "rank: 25 of 48 parameters identifiable"));
}

TEST_CASE("bad input: a clear message naming the offending value and exit status 1") {
  CommandResult r = run_tool("analyze puma560 --measure orientation");
  CHECK(r.exit_status == 1);
  CHECK(has(r.output, "unknown measurement 'orientation'"));

  // A position rig on a model without a tool point would measure the end
  // frame's origin silently; every command that takes a rig refuses it
  // alike, and --tool-point settles it.
  const std::string no_tool =
      shell_quote(scratch_file("no_tool.kin", "robot no_tool\nchain Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 1\nTx2 = 0.5\n").string());
  for (const std::string command : {"analyze", "synthesize", "plan", "generate"}) {
    CAPTURE(command);
    const std::string out =
        command == "generate" ? " --force --out " + shell_quote(KINSYNTH_ANALYSIS_SCRATCH_DIR) : "";
    r = run_tool(command + " " + no_tool + " --measure position" + out);
    CHECK(r.exit_status == 1);
    CHECK(has(r.output, "--measure position: no_tool has no tool point; give the measured point with --tool-point"));
    r = run_tool(command + " " + no_tool + " --measure relative-position" + out);
    CHECK(r.exit_status == 1);
    CHECK(has(r.output, "has no tool point"));
    r = run_tool(command + " " + no_tool + " --measure position --tool-point 0,0,0" + out);
    CHECK(r.exit_status == 0);
  }

  r = run_tool("analyze puma560 --samples 10");
  CHECK(r.exit_status == 1);
  CHECK(has(r.output, "too few samples: m = 10"));

  r = run_tool("analyze puma560 --tool-point 0.1,0.2");
  CHECK(r.exit_status == 1);
  CHECK(has(r.output, "--tool-point"));

  const auto stuck = scratch_file("stuck.kin", "robot stuck\nchain Rz(q1) [Tx]_1 Rz(q2)\nTx1 = 0.3\nlimits q2 10deg 10deg\n");
  r = run_tool("analyze " + shell_quote(stuck.string()));
  CHECK(r.exit_status == 1);
  // The model language refuses an empty range where it is written.
  CHECK(has(r.output, "stuck.kin:4:"));
  CHECK(has(r.output, "q2"));

  r = run_tool("complete no_such_robot");
  CHECK(r.exit_status == 1);
  CHECK(has(r.output, "no_such_robot"));
}
