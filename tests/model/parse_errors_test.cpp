// Every kind of malformed input is rejected with the file, line and column
// of the offending text and a message saying what was expected. Columns
// count characters (the fixed mark ° is one), starting at 1.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "parse/parser.hpp"
#include "io/printer.hpp"

namespace kinsynth {
namespace {

struct BadInput {
  const char* what;
  const char* text;
  int line;
  int column;
  const char* message;  // a part of the message that must appear
};

const std::vector<BadInput> bad_inputs = {
    {"unknown factor", "chain Rz(q1) Qx1\n", 1, 14, "unknown factor 'Qx1'"},
    {"unknown factor inside a block", "chain [Tx Qy]_1\n", 1, 11, "expected a block member"},
    {"elementary factor without index or argument", "chain Rz(q1) Tx [Ty]_1\n", 1, 17, "expected '(' after 'Tx'"},
    {"unbalanced '[' (block not closed)", "robot r\nchain Rz(q1) [Tx Ty\n", 2, 14, "unbalanced '['"},
    {"unbalanced ']' (no block open)", "chain Rz(q1) ]_1\n", 1, 14, "unbalanced ']'"},
    {"unbalanced '(' of a joint", "chain Rz(q1 [Tx]_1\n", 1, 13, "expected ')'"},
    {"unbalanced '(' at the end of the line", "chain Rz(\n", 1, 9, "unbalanced '('"},
    {"block without index", "chain [Tx]\n", 1, 11, "expected a block index"},
    {"empty block", "chain []_1\n", 1, 8, "empty block"},
    {"duplicate parameter name", "chain [Tx Ty]_1 Rz(q1) [Tx]_1\n", 1, 25, "duplicate parameter name 'Tx1'"},
    {"duplicate single parameter", "chain Tx1 Rz(q1) Tx1\n", 1, 18, "duplicate parameter name 'Tx1'"},
    {"duplicate joint variable", "chain Rz(q1) Rz(q1)\n", 1, 17, "duplicate joint variable 'q1'"},
    {"bad number", "chain Rz(q1) [Tx]_1\nTx1 = 1.2.3\n", 2, 7, "bad number '1.2.3'"},
    {"number out of range", "chain Rz(q1) [Tx]_1\nTx1 = 1e999\n", 2, 7, "number '1e999' is out of the range of a double"},
    // Finite but absurd values would overflow the analysis (squares of 1e308
    // are infinite) and come back as "rank 0" with a wrong explanation.
    {"a length beyond the model range", "chain Rz(q1) [Tx]_1\nTx1 = 1e308\n", 2, 7, "value 1e+308 of 'Tx1' is out of range"},
    {"a joint limit beyond the model range", "chain Rz(q1)\nlimits q1 -1e308 1\n", 2, 11, "out of range"},
    {"a tool point beyond the model range", "chain Rz(q1)\ntool 0 1e308 0\n", 2, 8, "of a tool point is out of range"},
    {"a DH length beyond the model range", "dh standard\nq1 R 1e308 0 0 0\nend\n", 2, 6, "out of range"},
    {"a constant beyond the model range", "chain Tx(2e4) Rz(q1)\n", 1, 10, "out of range"},
    {"a length in mm beyond the model range", "chain Rz(q1) [Tx]_1\nTx1 = 2e7 mm\n", 2, 7, "out of range"},
    // Printed models write block indices with at most six digits; a DH
    // table after block 999999 would print a model that does not read back.
    {"a DH table after block 999999", "chain [Tx]_999999\ndh standard\nq1 R 0 0 0 0\nend\n", 3, 1,
     "exceeds the largest block index, 999999"},
    // Bytes that are not UTF-8 must not end up in identifiers.
    {"a lone continuation byte inside a word", "robot a\x80""b\nchain Rz(q1)\n", 1, 8,
     "invalid UTF-8: byte 0x80 (a continuation byte without a lead byte)"},
    {"a lone continuation byte alone", "chain Rz(q1) \xBF\n", 1, 14, "invalid UTF-8: byte 0xBF"},
    {"a lead byte without its continuation", "chain Rz(q1) \xC3\n", 1, 14, "invalid UTF-8: byte 0xC3"},
    {"an overlong encoding", "chain Rz(q1) \xC0\xAF\n", 1, 14, "invalid UTF-8: byte 0xC0"},
    {"a byte-order mark", "\xEF\xBB\xBFrobot r\nchain Rz(q1)\n", 1, 1, "byte-order mark (bytes EF BB BF)"},
    {"a control character", "chain Rz(q1)\x01\n", 1, 13, "control character 0x01"},
    {"unknown unit", "chain Rz(q1) [Tx]_1\nTx1 = 3 furlong\n", 2, 9, "unknown unit 'furlong'"},
    {"angle unit on a length", "chain Rz(q1) [Tx]_1\nTx1 = 90deg\n", 2, 7, "length expected"},
    {"length unit on an angle", "chain Rz(q1) [Rx]_1\nRx1 = 2 mm\n", 2, 7, "angle expected"},
    {"angle unit on a prismatic joint's limits", "chain Tz(s)\nlimits s 0 90deg\n", 2, 12, "length expected"},
    {"length unit on a constant rotation", "chain Rx(5cm) Rz(q1)\n", 1, 10, "angle expected"},
    {"joint without variable", "chain Rz() [Tx]_1\n", 1, 10, "joint without variable"},
    {"fixed mark on a constant", "chain Rx(1)\xC2\xB0 Rz(q1)\n", 1, 12, "always fixed"},
    {"value missing after '='", "chain Rz(q1) [Tx]_1\nTx1 =\n", 2, 6, "expected a value"},
    {"unknown parameter in an assignment", "chain Rz(q1) [Tx]_1\nTy1 = 2\n", 2, 1, "unknown parameter 'Ty1'"},
    {"nominal value of a joint variable", "chain Rz(q1) [Tx]_1\nq1 = 2\n", 2, 1, "set its offset dq1"},
    {"nominal value given twice", "chain Rz(q1) [Tx]_1\nTx1 = 2\nTx1 = 3\n", 3, 1, "given twice"},
    {"DH table not closed", "robot r\ndh standard\n  q1 R 0 0 0 0\n", 2, 1, "DH table is not closed"},
    {"DH table without rows", "dh standard\nend\n", 1, 1, "DH table has no rows"},
    {"unknown DH convention", "dh craig\n", 1, 4, "unknown DH convention 'craig'"},
    {"DH row with a value missing", "dh standard\nq1 R 0 0 0\nend\n", 2, 11, "expected theta"},
    {"DH row with an unknown joint type", "dh standard\nq1 X 0 0 0 0\nend\n", 2, 4, "unknown joint type 'X'"},
    {"DH row with a length unit on alpha", "dh standard\nq1 R 0 5mm 0 0\nend\n", 2, 8, "angle expected"},
    {"DH row with a value too many", "dh modified\nq1 R 0 0 0 0 7\nend\n", 2, 14, "expected end of line"},
    {"duplicate joint in a DH table", "dh standard\nq1 R 0 0 0 0\nq1 R 0 0 0 0\nend\n", 3, 1, "duplicate joint variable 'q1'"},
    {"empty range of limits", "chain Rz(q1)\nlimits q1 10deg -10deg\n", 2, 11, "empty joint range"},
    {"limits of an unknown joint", "chain Rz(q1)\nlimits q9 0 1\n", 2, 8, "unknown joint variable 'q9'"},
    {"limits given twice", "chain Rz(q1)\nlimits q1 0 1\nlimits q1 0 2\n", 3, 8, "given twice"},
    {"tool point with two coordinates", "chain Rz(q1)\ntool 1 2\n", 2, 9, "three coordinates"},
    {"tool point given twice", "chain Rz(q1)\ntool 0 0 0\ntool 0 0 1\n", 3, 1, "tool point given twice"},
    {"robot name given twice", "robot a\nrobot b\nchain Rz(q1)\n", 2, 7, "robot name given twice"},
    {"unknown statement", "robot r\nchian Rz(q1)\n", 2, 1, "unknown statement 'chian'"},
    {"statement starting with a number", "chain Rz(q1)\n3 = 4\n", 2, 1, "expected a statement"},
    {"chain without factors", "chain\n", 1, 6, "expected factors"},
    {"unexpected character", "chain Rz(q1) $\n", 1, 14, "unexpected character '$'"},
    {"columns count characters, not bytes", "chain [Tx\xC2\xB0 Ty]_1 Qz\n", 1, 18, "unknown factor 'Qz'"},
    {"no factors at all (reported at the end of the file)", "robot r\n# nothing else\n", 2, 1, "the model has no factors"},
};

TEST_CASE("each malformed input names its line, column and what was expected") {
  for (const BadInput& bad : bad_inputs) {
    INFO(bad.what << ":\n" << bad.text);
    bool thrown = false;
    try {
      parse_model(bad.text, "robot.kin");
    } catch (const ParseError& e) {
      thrown = true;
      CHECK(e.where().file == "robot.kin");
      CHECK(e.where().line == bad.line);
      CHECK(e.where().column == bad.column);
      CHECK_MESSAGE(e.message().find(bad.message) != std::string::npos, "message: " << e.message());
      // The form editors and compilers use, so tools can jump to the place.
      const std::string prefix = "robot.kin:" + std::to_string(bad.line) + ":" + std::to_string(bad.column) + ": error: ";
      CHECK(std::string(e.what()).starts_with(prefix));
    } catch (const std::exception& e) {
      FAIL("not a ParseError: " << e.what());
    }
    CHECK_MESSAGE(thrown, "accepted");
  }
}

TEST_CASE("a missing model file is an error naming the file and the reason, without a line") {
  try {
    load_model("/nonexistent/robot.kin");
    FAIL("loaded a file that does not exist");
  } catch (const ParseError& e) {
    CHECK(e.where().file == "/nonexistent/robot.kin");
    CHECK(e.message() == "cannot open the model file: No such file or directory");
    CHECK(std::string(e.what()) == "/nonexistent/robot.kin: error: cannot open the model file: No such file or directory");
  }
}

TEST_CASE("a NUL byte (a binary file) is refused at its place") {
  CHECK_THROWS_WITH_AS(parse_model(std::string_view("chain Rz(q1)\0\n", 14), "bin.kin"),
                       doctest::Contains("bin.kin:1:13: error: control character 0x00"), ParseError);
}

TEST_CASE("a directory is not read as an empty model") {
  CHECK_THROWS_WITH_AS(load_model(KINSYNTH_ROBOTS_DIR), doctest::Contains("is a directory, not a model file"), ParseError);
}

TEST_CASE("an endless or huge input stops at the size limit") {
  CHECK_THROWS_WITH_AS(load_model("/dev/zero"), doctest::Contains("larger than the limit of 64 MiB"), ParseError);
}

TEST_CASE("a model after block 999998 still prints and reads back") {
  const Model m = parse_model("chain [Tx]_999998\ndh standard\nq1 R 0.5 0 0 0\nend\n");
  CHECK(m.parameters.back().block == 999999);
  CHECK(parse_model(print_model(m)) == m);
}

TEST_CASE("a value at the edge of the model range is accepted") {
  const Model m = parse_model("chain Rz(q1) [Tx]_1\nTx1 = 1e4\ntool 0 0 -1e4\n");
  CHECK(m.parameters.back().nominal == 1e4);
}

}  // namespace
}  // namespace kinsynth
