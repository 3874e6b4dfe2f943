// Strings from the input that reach generated code cannot change what the
// code means: names must be usable identifiers, comments end at their line,
// string literals hold exactly the bytes given.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "codegen/cpp_text.hpp"
#include "codegen/generate_code.hpp"
#include "parse/parser.hpp"
#include "support/shell_command.hpp"

namespace kinsynth {
namespace {

namespace fs = std::filesystem;

TEST_CASE("names that would not compile, or that the implementation reserves, are refused") {
  for (const char* bad : {"class", "namespace", "co_await", "and", "std", "NULL", "errno", "_Upper", "_X1", "a__b",
                          "__x", "9lives", "a-b", "", "gr\xC3\xBCn"}) {
    CAPTURE(bad);
    CHECK(cpp_identifier_problem(bad).has_value());
  }
  for (const char* good : {"puma560", "ur5e", "arm_7", "_lower", "x", "Class", "standard"}) {
    CAPTURE(good);
    CHECK(!cpp_identifier_problem(good).has_value());
  }
  CHECK(*cpp_identifier_problem("class") == "it is a C++ keyword");
}

TEST_CASE("comment text cannot end its line or splice the next one") {
  CHECK(cpp_comment_text("robot.kin") == "robot.kin");
  CHECK(cpp_comment_text("a\n#error x") == "a\\x0A#error x");
  CHECK(cpp_comment_text("end\\") == "end\\\\");
  CHECK(cpp_comment_text("r\r\xC3\xBC") == "r\\x0D\\xC3\\xBC");
}

TEST_CASE("string literals escape quotes, backslashes and bytes outside printable ASCII") {
  CHECK(cpp_string_literal("q1") == "\"q1\"");
  CHECK(cpp_string_literal("a\"b\\c\n") == "\"a\\\"b\\\\c\\012\"");
  CHECK(cpp_string_literal("?\?=") == "\"\\077\\077=\"");
}

TEST_CASE("a command line with a newline cannot inject lines into the header") {
  const Model model = parse_model("robot r\nchain Rz(q1) [Tx]_1\nTx1 = 1\n");
  const auto files =
      generate_code(model, Measurement::Position, {"r", "kinsynth generate evil\n#error injected\n.kin --name r"});
  const std::string& text = files.at(0).contents;
  CHECK(text.find("\n#error") == std::string::npos);
  // Everything before the include guard is one comment line per line.
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line) && !line.starts_with("#pragma once")) CHECK((line.empty() || line.starts_with("//")));
}

TEST_CASE("a model file whose name holds a newline gets an escaped, one-line command comment") {
  const fs::path dir = fs::path(KINSYNTH_SCRATCH_DIR) / "injection";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path model = dir / "evil\n#error injected\n.kin";
  std::ofstream(model) << "robot evil\nchain Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 1\nTx2 = 0.5\ntool 0 0 0\n";
  using testing::shell_quote;
  const auto r = testing::run_command(shell_quote(KINSYNTH_EXECUTABLE) + " generate " + shell_quote(model.string()) +
                                      " --measure position --as-written --out " + shell_quote(dir.string()));
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  std::ifstream in(dir / "evil.hpp");
  std::ostringstream s;
  s << in.rdbuf();
  CHECK(s.str().find("\n#error") == std::string::npos);
  CHECK(s.str().find("evil\\x0A#error injected\\x0A.kin") != std::string::npos);
}

}  // namespace
}  // namespace kinsynth
