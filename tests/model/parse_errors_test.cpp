// Every kind of malformed input is rejected with the file, line and column
// of the offending text and a message saying what was expected. Columns
// count characters (the fixed mark ° is one), starting at 1.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "parse/parser.hpp"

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
    {"number out of range", "chain Rz(q1) [Tx]_1\nTx1 = 1e999\n", 2, 7, "bad number '1e999'"},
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

TEST_CASE("a missing model file is an error naming the file") {
  try {
    load_model("/nonexistent/robot.kin");
    FAIL("loaded a file that does not exist");
  } catch (const ParseError& e) {
    CHECK(e.where().file == "/nonexistent/robot.kin");
    CHECK(e.message().find("cannot open") != std::string::npos);
  }
}

}  // namespace
}  // namespace kinsynth
