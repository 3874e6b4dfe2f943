// Every command against hostile input: empty, binary, endless and unreadable
// files, a directory, a dangling symbolic link, malformed values, outputs
// that cannot be written. Each run must exit 1 (bad input) or 2 (misuse of
// the command line) with a message naming the file, line or option and what
// is wrong, must leave no partial output file, and must keep an old output
// file as it was.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tool_runner.hpp"

namespace kinsynth {
namespace {

namespace fs = std::filesystem;

const std::string old_contents = "# a file the user wants to keep\n";

fs::path scratch_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::path(KINSYNTH_CLI_SCRATCH_DIR) / "catalogue";
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string file(const std::string& name, const std::string& text) {
  const fs::path p = scratch_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Files in the scratch directory whose names no case created: a temporary
// or partial output left behind.
std::vector<std::string> stray_files(const std::vector<std::string>& known) {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(scratch_dir())) {
    const std::string name = entry.path().filename().string();
    if (std::find(known.begin(), known.end(), name) == known.end()) out.push_back(name);
  }
  return out;
}

struct Case {
  std::string what;
  std::vector<std::string> args;
  std::vector<std::string> message;  // every part must appear in the output
  std::string shell_prefix = "";     // e.g. a resource limit for the run
};

// A model argument of each hostile kind, and what the message must say.
struct HostileFile {
  std::string what, path;
  std::vector<std::string> message;
};

std::vector<HostileFile> hostile_models() {
  std::vector<HostileFile> h = {
      {"an empty file", file("empty.kin", ""), {"empty.kin:1:1: error: the model has no factors"}},
      {"a binary file", file("binary.kin", std::string("\x7F" "ELF\x02\x01\x01\0\0\0", 10)),
       {"binary.kin:1:1: error: control character 0x7F"}},
      {"bytes that are not UTF-8", file("latin1.kin", "robot gr\xFC" "n\nchain Rz(q1)\n"),
       {"latin1.kin:1:9: error: invalid UTF-8: byte 0xFC"}},
      {"a byte-order mark", file("bom.kin", "\xEF\xBB\xBFrobot r\nchain Rz(q1)\n"),
       {"bom.kin:1:1: error:", "byte-order mark"}},
      {"a directory", KINSYNTH_ROBOTS_DIR, {"robots: error: is a directory, not a model file"}},
      {"an endless file", "/dev/zero", {"/dev/zero: error: the model file is larger than the limit of 64 MiB"}},
      {"a file that cannot be read", "/proc/self/mem", {"/proc/self/mem: error: cannot read the model file: "}},
      {"a dangling symbolic link", (scratch_dir() / "dangling.kin").string(),
       {"dangling.kin' and no built-in robot of that name"}},
      {"a value beyond the model range", file("huge.kin", "chain Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 1e308\n"),
       {"huge.kin:2:7: error: value 1e+308 of 'Tx1' is out of range"}},
      {"a lone continuation byte in a name", file("utf8.kin", "robot a\x80" "b\nchain Rz(q1)\n"),
       {"utf8.kin:1:8: error: invalid UTF-8: byte 0x80"}},
  };
  if (::geteuid() != 0) {  // root reads any file
    const std::string locked = file("locked.kin", "chain Rz(q1)\n");
    fs::permissions(locked, fs::perms::none);
    h.push_back({"a file without read permission", locked, {"locked.kin: error: cannot open the model file: Permission denied"}});
  }
  fs::create_symlink("/nonexistent/robot.kin", scratch_dir() / "dangling.kin");
  return h;
}

// The command lines of every command that reads a model, with the model
// argument first; each is valid for planar2r.
std::vector<std::vector<std::string>> model_commands(const std::string& data, const std::string& out) {
  return {{"show"},
          {"fk", "--q", "0, 0"},
          {"complete"},
          {"analyze"},
          {"synthesize"},
          {"plan", "--per-axis", "3"},
          {"simulate", "--configurations", "5", "--out", out, "--force"},
          {"identify-axes", "--data", data, "--out", out, "--force"},
          {"identify", "--data", data, "--out", out, "--force"},
          {"generate", "--measure", "position", "--name", "p", "--out", scratch_dir().string()}};
}

std::vector<Case> catalogue() {
  const std::string out = (scratch_dir() / "old_output.txt").string();
  const std::string data =
      file("axes.csv", "q1, q2, x, y, z\n0, 0, 1, 0, 0\n1, 0, 0.54, 0.84, 0\n2, 0, -0.42, 0.91, 0\n"
                       "0, 1, 0.77, 0.46, 0\n0, 2, 0.5, 0.5, 0\n");
  std::vector<Case> cases;
  for (const HostileFile& h : hostile_models()) {
    for (std::vector<std::string> command : model_commands(data, out)) {
      command.insert(command.begin() + 1, h.path);
      cases.push_back({command[0] + " with " + h.what, command, h.message});
    }
  }
  // Measurement files.
  const std::string header = "q1, q2, x, y, z\n";
  const std::vector<HostileFile> hostile_data = {
      {"an empty file", file("empty.csv", ""), {"empty.csv:1:1: error: no header line"}},
      {"a binary file", file("binary.csv", std::string("PK\x03\x04\0\0", 6)), {"binary.csv:1:3: error: control character 0x03"}},
      {"a directory", KINSYNTH_ROBOTS_DIR, {"robots: error: is a directory, not a measurement file"}},
      {"an endless file", "/dev/zero", {"/dev/zero: error: the measurement file is larger than the limit"}},
      {"a coordinate named twice", file("xxz.csv", "q1, q2, x, x, z\n0, 0, 1, 2, 3\n"),
       {"xxz.csv:1:12: error: column 'x' given twice"}},
      {"a rotation named twice", file("rxrx.csv", "q1, q2, x, y, z, rx, rx, rz\n0, 0, 1, 2, 3, 0, 0, 0\n"),
       {"rxrx.csv:1:22: error: column 'rx' given twice"}},
      {"an empty field and an extra value", file("shift.csv", header + "0,,1,2,3,4\n"),
       {"shift.csv:2:3: error: empty field before this comma"}},
      {"a header only", file("header.csv", header), {"header.csv:1:1: error: no measurements after the header"}},
      {"a row too short", file("short.csv", header + "0, 0, 1, 2\n"), {"short.csv:2:11: error: 5 values expected, found 4"}},
  };
  for (const HostileFile& h : hostile_data) {
    cases.push_back({"identify with " + h.what, {"identify", "planar2r", "--data", h.path, "--out", out, "--force"}, h.message});
    cases.push_back({"identify-axes with " + h.what, {"identify-axes", "planar2r", "--data", h.path, "--out", out, "--force"},
                     h.message});
  }
  // Options.
  const auto add = [&](std::string what, std::vector<std::string> args, std::vector<std::string> message) {
    cases.push_back({std::move(what), std::move(args), std::move(message)});
  };
  add("an empty joint value", {"fk", "planar2r", "--q", "0,,0"}, {"--q: empty field before this comma at character 3"});
  add("a trailing comma", {"fk", "planar2r", "--q", "0, 0,"}, {"--q: empty field after this comma"});
  add("a joint value beyond range", {"fk", "planar2r", "--q", "1e308, 0"}, {"--q: value '1e308' is out of range"});
  add("a tool point beyond range", {"analyze", "planar2r", "--tool-point", "0, 0, 1e308"},
      {"--tool-point: value '1e308' is out of range"});
  add("a huge sample count", {"analyze", "puma560", "--samples", "1000000000"},
      {"--samples", "1000000000", "must be an integer from 0 to 100000"});
  add("a negative seed", {"analyze", "puma560", "--seed", "-1"}, {"--seed: must be a non-negative integer of at most 20 digits, got '-1'"});
  add("a negative seed of simulate", {"simulate", "planar2r", "--configurations", "3", "--seed", "-1", "--out", out},
      {"--seed: must be a non-negative integer of at most 20 digits, got '-1'"});
  add("a huge configuration count",
      {"simulate", "planar2r", "--configurations", "1000000000", "--out", out, "--force"},
      {"--configurations", "1000000000", "must be an integer from 0 to 100000"});
  add("negative iterations", {"identify", "planar2r", "--data", data, "--max-iterations", "-5"},
      {"--max-iterations", "-5", "must be an integer from 1 to 10000"});
  // Integer options state their own bounds, never the largest double.
  add("a negative plan limit of simulate", {"simulate", "planar2r", "--per-axis", "3", "--max-configurations", "-1", "--out", out},
      {"--max-configurations: must be an integer from 1 to 100000, got '-1'"});
  add("a fractional pose count", {"plan", "planar2r", "--poses", "2.5"},
      {"--poses: must be an integer from 1 to 100000, got '2.5'"});
  add("zero exchange sweeps", {"plan", "planar2r", "--poses", "5", "--max-sweeps", "0"},
      {"--max-sweeps: must be an integer from 1 to 10000, got '0'"});
  add("a huge plan limit", {"plan", "planar2r", "--max-configurations", "1e9"},
      {"--max-configurations: must be an integer from 1 to 100000, got '1e9'"});
  add("negative runs", {"study", "fig2", "--runs", "-3"}, {"--runs: must be an integer from 1 to 100000, got '-3'"});
  add("a column limit of derive beyond range", {"derive", "planar2r", "--max-parameters", "1000"},
      {"--max-parameters: must be an integer from 1 to 100, got '1000'"});
  add("a noise beyond range", {"simulate", "planar2r", "--configurations", "3", "--noise", "1e308", "--out", out, "--force"},
      {"--noise: value '1e308' is out of range"});
  for (const std::string name : {"class", "std", "_Upper", "a__b", "NULL", "9lives", "a-b"})
    add("--name " + name, {"generate", "planar2r", "--name", name, "--out", scratch_dir().string()},
        {"--name '" + name + "' is not usable as a C++ identifier"});
  add("a keyword as robot name", {"generate", file("keyword.kin", "robot class\nchain Rz(q1) [Tx]_1\nTx1 = 1\n"), "--out",
                                  scratch_dir().string()},
      {"the robot name 'class' cannot name the generated code (it is a C++ keyword); give --name"});
  // Outputs.
  add("an output that exists, without --force", {"simulate", "planar2r", "--configurations", "3", "--out", out},
      {"old_output.txt' exists; pass --force to replace it"});
  add("the same file for two outputs",
      {"simulate", "planar2r", "--configurations", "3", "--out", out, "--truth-out", out, "--force"},
      {"--out and --truth-out name the same file", "old_output.txt"});
  add("the same file for two outputs, spelt differently",
      {"simulate", "planar2r", "--configurations", "3", "--out", out, "--truth-out",
       (scratch_dir() / "." / "old_output.txt").string(), "--force"},
      {"--out and --truth-out name the same file"});
  add("an output that is a directory",
      {"simulate", "planar2r", "--configurations", "3", "--out", scratch_dir().string(), "--force"},
      {"catalogue': it is a directory"});
  add("an output where no file can be created",
      {"simulate", "planar2r", "--configurations", "3", "--out", "/proc/kinsynth.csv"},
      {"cannot write '/proc/kinsynth.csv': cannot create a file in '/proc'"});
  add("no joints for identify-axes", {"identify-axes", file("nojoint.kin", "chain [Tx]_1\nTx1 = 1\n"), "--data", data},
      {"nojoint.kin: the model has no joints"});
  // A disk that fills up while the output is written (the file size limit
  // stands in for it): the old file stays whole.
  cases.push_back({"a disk that fills up",
                   {"simulate", "planar2r", "--configurations", "2000", "--out", out, "--force"},
                   {"writing '" + out + "' failed (write): File too large; the previous file, if any, is unchanged"},
                   "trap '' XFSZ; ulimit -f 8; "});
  return cases;
}

TEST_CASE("hostile input to every command is refused cleanly, and old outputs survive") {
  const std::vector<Case> cases = catalogue();
  const fs::path out = scratch_dir() / "old_output.txt";
  std::vector<std::string> known;
  for (const auto& entry : fs::directory_iterator(scratch_dir())) known.push_back(entry.path().filename().string());
  known.push_back(out.filename().string());
  for (const Case& c : cases) {
    std::ofstream(out, std::ios::binary) << old_contents;
    std::string command = c.shell_prefix + testing::shell_quote(KINSYNTH_TOOL);
    for (const std::string& a : c.args) command += " " + testing::shell_quote(a);
    INFO(c.what);
    INFO(command);
    const testing::CommandResult r = testing::run_command(command);
    INFO(r.output);
    CHECK((r.exit_status == 1 || r.exit_status == 2));
    for (const std::string& part : c.message) CHECK_MESSAGE(r.output.find(part) != std::string::npos, "expected: " << part);
    CHECK(read(out) == old_contents);
    CHECK(stray_files(known).empty());
    CHECK(r.output.find(":0:0") == std::string::npos);
    // The largest double's digits: a bound no user can read.
    CHECK(r.output.find("1797693134862315") == std::string::npos);
  }
  MESSAGE(cases.size() << " hostile runs");
}

TEST_CASE("a write through a symbolic link replaces the target and keeps the link") {
  const fs::path target = scratch_dir() / "link_target.csv";
  const fs::path link = scratch_dir() / "link.csv";
  std::ofstream(target) << old_contents;
  fs::remove(link);
  fs::create_symlink(target, link);
  const auto r = testing::run_kinsynth({"simulate", "planar2r", "--configurations", "3", "--out", link.string(), "--force"});
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  CHECK(fs::is_symlink(link));
  CHECK(read(target).starts_with("# simulated 3 measurements"));
}

}  // namespace
}  // namespace kinsynth
