// The reference robots ship as model files with the data the project's
// specification gives for them.
#include <doctest/doctest.h>

#include <numbers>

#include "parse/parser.hpp"

namespace kinsynth {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

Model robot(const std::string& name) { return load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + name + ".kin"); }

double nominal(const Model& m, std::string_view name) {
  const auto i = m.find_parameter(name);
  REQUIRE_MESSAGE(i.has_value(), "no parameter " << name);
  return m.parameters[*i].nominal;
}

std::string joint_types(const Model& m) {
  std::string s;
  for (const Joint& j : m.joints) s += j.type == JointType::Revolute ? 'R' : 'P';
  return s;
}

TEST_CASE("planar 2R: a1 = 0.25, a2 = 0.16") {
  const Model m = robot("planar2r");
  CHECK(m.name == "planar2r");
  CHECK(joint_types(m) == "RR");
  CHECK(nominal(m, "Tx1") == 0.25);
  CHECK(nominal(m, "Tx2") == 0.16);
}

TEST_CASE("SCARA is RRPR with links of 250 mm and 160 mm") {
  const Model m = robot("scara");
  CHECK(joint_types(m) == "RRPR");
  CHECK(nominal(m, "Tx1") == doctest::Approx(0.25).epsilon(1e-15));
  CHECK(nominal(m, "Tx2") == doctest::Approx(0.16).epsilon(1e-15));
}

TEST_CASE("PUMA-560 carries the standard DH table a, d, alpha") {
  const Model m = robot("puma560");
  CHECK(joint_types(m) == "RRRRRR");
  const double a[] = {0, 0.4318, 0.0203, 0, 0, 0};
  const double d[] = {0, 0, 0.15005, 0.4318, 0, 0};
  const double alpha[] = {90, 0, -90, 90, -90, 0};
  for (int i = 0; i < 6; ++i) {
    const std::string block = std::to_string(i + 1);
    INFO("link " << block);
    CHECK(nominal(m, "Tx" + block) == a[i]);
    CHECK(nominal(m, "Tz" + block) == d[i]);
    CHECK(nominal(m, "Rx" + block) == doctest::Approx(alpha[i] * deg).epsilon(1e-15));
    CHECK(nominal(m, "dq" + block) == 0.0);
  }
}

TEST_CASE("Stanford arm is RRPRRR and the 7-DOF arm has seven revolute joints") {
  CHECK(joint_types(robot("stanford")) == "RRPRRR");
  CHECK(joint_types(robot("arm7")) == "RRRRRRR");
}

}  // namespace
}  // namespace kinsynth
