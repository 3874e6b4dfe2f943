// What the notation means: names, kinds, roles, units, fixed marks,
// constants and the statements around the chain.
#include <doctest/doctest.h>

#include <numbers>

#include "parse/parser.hpp"

namespace kinsynth {
namespace {

constexpr double pi = std::numbers::pi;

const Parameter& parameter(const Model& m, std::string_view name) {
  const auto i = m.find_parameter(name);
  REQUIRE_MESSAGE(i.has_value(), "no parameter " << name);
  return m.parameters[*i];
}

TEST_CASE("block members are named after the block and keep the written order") {
  const Model m = parse_model("chain [Tx Ty Tz Rx Ry Rz]_0 Rz(q1) [Ry Tx]_1 Tz(q2) Tx7\n");
  std::vector<std::string> names;
  for (const Parameter& p : m.parameters) names.push_back(p.name);
  CHECK(names == std::vector<std::string>{"Tx0", "Ty0", "Tz0", "Rx0", "Ry0", "Rz0", "dq1", "Ry1", "Tx1", "dq2", "Tx7"});
  CHECK(parameter(m, "Ry1").motion == Elementary{Motion::Rotation, Axis::Y});
  CHECK(parameter(m, "Ry1").block == 1);
  CHECK(parameter(m, "Tx7").block == 7);
  REQUIRE(m.factors.size() == 11);
  CHECK(m.factors[6].kind == Factor::Kind::Joint);
}

TEST_CASE("roles: base before the first joint, tool after the last, offsets, links between") {
  const Model m = parse_model("chain [Tx Rz]_0 Rx(q1) [Ty]_1 Ty(q2) [Rx]_2\n");
  CHECK(parameter(m, "Tx0").role == ParameterRole::Base);
  CHECK(parameter(m, "Rz0").role == ParameterRole::Base);
  CHECK(parameter(m, "dq1").role == ParameterRole::JointOffset);
  CHECK(parameter(m, "Ty1").role == ParameterRole::Link);
  CHECK(parameter(m, "dq2").role == ParameterRole::JointOffset);
  CHECK(parameter(m, "Rx2").role == ParameterRole::Tool);
}

TEST_CASE("joints on any axis, revolute from R and prismatic from T, with default limits") {
  const Model m = parse_model("chain Rx(a) Ty(b) Rz(c)\n");
  REQUIRE(m.dof() == 3);
  CHECK(m.joints[0].type == JointType::Revolute);
  CHECK(m.joints[0].axis == Axis::X);
  CHECK(m.joints[1].type == JointType::Prismatic);
  CHECK(m.joints[1].axis == Axis::Y);
  CHECK(m.parameters[m.joints[1].offset].name == "db");
  CHECK(m.joints[0].lower == -default_revolute_limit);
  CHECK(m.joints[0].upper == default_revolute_limit);
  CHECK(m.joints[1].lower == default_prismatic_lower);
  CHECK(m.joints[1].upper == default_prismatic_upper);
}

// Unit factors are exact powers of ten or pi/180, so the tolerance only
// covers the rounding of one multiplication.
TEST_CASE("units: metres and radians by default, cm, mm and deg when written") {
  const Model m = parse_model(
      "chain Rz(q1) [Tx Ty Tz Rx Ry Rz]_1 Tz(q2)\n"
      "Tx1 = 0.4318\nTy1 = 43.18 cm\nTz1 = 431.8mm\nRx1 = 90deg\nRy1 = -0.5 rad\nRz1 = 1.25\n"
      "dq1 = -30 deg\ndq2 = 2 cm\n"
      "limits q1 -160deg 160deg\nlimits q2 -200mm 0.3\n");
  CHECK(parameter(m, "Tx1").nominal == 0.4318);
  CHECK(parameter(m, "Ty1").nominal == doctest::Approx(0.4318).epsilon(1e-15));
  CHECK(parameter(m, "Tz1").nominal == doctest::Approx(0.4318).epsilon(1e-15));
  CHECK(parameter(m, "Rx1").nominal == doctest::Approx(pi / 2).epsilon(1e-15));
  CHECK(parameter(m, "Ry1").nominal == -0.5);
  CHECK(parameter(m, "Rz1").nominal == 1.25);
  CHECK(parameter(m, "dq1").nominal == doctest::Approx(-pi / 6).epsilon(1e-15));
  CHECK(parameter(m, "dq2").nominal == doctest::Approx(0.02).epsilon(1e-15));
  CHECK(m.joints[0].lower == doctest::Approx(-160 * pi / 180).epsilon(1e-15));
  CHECK(m.joints[0].upper == doctest::Approx(160 * pi / 180).epsilon(1e-15));
  CHECK(m.joints[1].lower == doctest::Approx(-0.2).epsilon(1e-15));
  CHECK(m.joints[1].upper == 0.3);
}

TEST_CASE("the fixed mark, written ° or ^o, on members, blocks, single parameters and joints") {
  const Model m = parse_model(
      "chain [Tx° Ty^o Tz]_0 Rz(q1)° [Tx Rx]_1° Rz(q2)^o Ty2° Rz(q3) Tz3 ^o Rx3\n");
  CHECK(parameter(m, "Tx0").fixed);
  CHECK(parameter(m, "Ty0").fixed);
  CHECK_FALSE(parameter(m, "Tz0").fixed);
  CHECK(parameter(m, "dq1").fixed);
  CHECK(parameter(m, "Tx1").fixed);
  CHECK(parameter(m, "Rx1").fixed);
  CHECK(parameter(m, "dq2").fixed);
  CHECK(parameter(m, "Ty2").fixed);
  CHECK_FALSE(parameter(m, "dq3").fixed);
  CHECK(parameter(m, "Tz3").fixed);
  CHECK_FALSE(parameter(m, "Rx3").fixed);
  CHECK(m.free_parameters().size() == 3);
}

TEST_CASE("constants are factors with a value and no parameter") {
  const Model m = parse_model("chain Rx(90deg) Rz(q1) Tz(10 cm) [Tx]_1 Ry(-0.25)\n");
  REQUIRE(m.factors.size() == 5);
  CHECK(m.parameter_count() == 2);  // dq1 and Tx1
  CHECK(m.factors[0].kind == Factor::Kind::Constant);
  CHECK(m.factors[0].motion == Elementary{Motion::Rotation, Axis::X});
  CHECK(m.factors[0].value == doctest::Approx(pi / 2).epsilon(1e-15));
  CHECK(m.factors[2].value == doctest::Approx(0.1).epsilon(1e-15));
  CHECK(m.factors[4].value == -0.25);
}

TEST_CASE("several chain lines append, statements may come in any order, comments are ignored") {
  const Model one_line = parse_model(
      "robot arm\nchain [Tz]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 0.25\nTx2 = 0.16\nlimits q2 -1 1\ntool 0.1 0 0\n");
  const Model spread = parse_model(
      "# a comment line\n"
      "Tx2 = 0.16   # nominal before the chain that declares it\n"
      "limits q2 -1 1\n"
      "\n"
      "chain: [Tz]_0 Rz(q1)\n"
      "tool 100mm, 0, 0\n"
      "chain [Tx]_1 Rz(q2) [Tx]_2  # the second chain line continues the first\n"
      "robot arm\n"
      "Tx1 = 0.25\n");
  CHECK(spread == one_line);
  CHECK(one_line.name == "arm");
  REQUIRE(one_line.tool_point.has_value());
  CHECK(*one_line.tool_point == Eigen::Vector3d(0.1, 0, 0));
}

TEST_CASE("a model without tool point measures the origin of the last frame") {
  const Model m = parse_model("chain Rz(q1) [Tx]_1\n");
  CHECK_FALSE(m.tool_point.has_value());
  CHECK(m.tool_point_or_origin() == Eigen::Vector3d::Zero());
}

TEST_CASE("Windows line ends and tabs are accepted") {
  const Model crlf = parse_model("robot r\r\nchain\tRz(q1)\t[Tx]_1\r\nTx1 = 2\r\n");
  const Model lf = parse_model("robot r\nchain Rz(q1) [Tx]_1\nTx1 = 2\n");
  CHECK(crlf == lf);
}

}  // namespace
}  // namespace kinsynth
