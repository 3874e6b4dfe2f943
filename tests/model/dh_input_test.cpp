// DH tables are an input form: each row becomes the factors documented in
// parse/dh_table.hpp. Each expected model is written out by hand in the
// notation from that documentation.
#include <doctest/doctest.h>

#include "parse/parser.hpp"

namespace kinsynth {
namespace {

TEST_CASE("standard DH, revolute row: Rz(q_i) [Tz Tx Rx]_i with dq_i = theta_i") {
  const Model from_table = parse_model(
      "dh standard\n"
      "# joint type a alpha d theta\n"
      "  q1    R    0.1  90deg  0.2  0.3\n"
      "  q2    R    0.4  0      0    -10deg\n"
      "end\n");
  const Model by_hand = parse_model(
      "chain Rz(q1) [Tz Tx Rx]_1 Rz(q2) [Tz Tx Rx]_2\n"
      "dq1 = 0.3\nTz1 = 0.2\nTx1 = 0.1\nRx1 = 90deg\n"
      "Tx2 = 0.4\ndq2 = -10deg\n");
  CHECK(from_table == by_hand);
}

TEST_CASE("standard DH, prismatic row: Rz_{i-1} Tz(q_i) [Tx Rx]_i with dq_i = d_i") {
  const Model from_table = parse_model(
      "dh standard\n"
      "  q1 R 0    -90deg 0.412 0\n"
      "  q2 P 0.05  0     0.3   -90deg\n"
      "end\n");
  const Model by_hand = parse_model(
      "chain Rz(q1) [Tz Tx Rx]_1 [Rz]_1 Tz(q2) [Tx Rx]_2\n"
      "Tz1 = 0.412\nRx1 = -90deg\nRz1 = -90deg\ndq2 = 0.3\nTx2 = 0.05\n");
  CHECK(from_table == by_hand);
}

TEST_CASE("modified DH: [Tx Rx]_{i-1} Rz(q_i) [Tz]_i and [Tx Rx Rz]_{i-1} Tz(q_i)") {
  const Model from_table = parse_model(
      "dh modified\n"
      "  q1 R 0    0     0.5  0.1\n"
      "  q2 R 0.3  90deg 0    0\n"
      "  q3 P 0.2  -90deg 0.25 20deg\n"
      "end\n");
  const Model by_hand = parse_model(
      "chain [Tx Rx]_0 Rz(q1) [Tz]_1 [Tx Rx]_1 Rz(q2) [Tz]_2 [Tx Rx Rz]_2 Tz(q3)\n"
      "dq1 = 0.1\nTz1 = 0.5\nTx1 = 0.3\nRx1 = 90deg\nTx2 = 0.2\nRx2 = -90deg\nRz2 = 20deg\ndq3 = 0.25\n");
  CHECK(from_table == by_hand);
}

TEST_CASE("a DH table continues a chain written before it, and a chain may follow it") {
  const Model mixed = parse_model(
      "chain [Tx Ty Tz]_0\n"
      "dh standard\n"
      "  q1 R 0.25 0 0 0\n"
      "end\n"
      "chain Rz(q2) [Tx]_2\n");
  const Model by_hand = parse_model("chain [Tx Ty Tz]_0 Rz(q1) [Tz Tx Rx]_1 Rz(q2) [Tx]_2\nTx1 = 0.25\n");
  CHECK(mixed == by_hand);
}

}  // namespace
}  // namespace kinsynth
