// kinsynth fk prints the end pose; the printed numbers are compared with the
// library's forward kinematics.
//
// Tolerances: the matrix is printed with 6 decimals (rounding <= 5e-7, so
// 1e-6), the tool point with 6 significant digits of values below 2 m
// (rounding <= 5e-6, so 1e-5).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>

#include "kinematics/forward.hpp"
#include "parse/parser.hpp"
#include "model/notation.hpp"
#include "tool_runner.hpp"

namespace kinsynth {
namespace {

struct PrintedPose {
  Eigen::Matrix4d transform;
  std::optional<Eigen::Vector3d> tool_point;
};

PrintedPose read_fk_output(const std::string& output) {
  PrintedPose out;
  const auto at = output.find("transform:\n");
  REQUIRE(at != std::string::npos);
  std::istringstream rows(output.substr(at + 11));
  for (int r = 0; r < 4; ++r) {
    std::string line;
    std::getline(rows, line);
    REQUIRE(std::sscanf(line.c_str(), " [ %lf %lf %lf %lf ]", &out.transform(r, 0), &out.transform(r, 1),
                        &out.transform(r, 2), &out.transform(r, 3)) == 4);
  }
  const auto tool = output.find("tool point: ");
  if (tool != std::string::npos) {
    Eigen::Vector3d t;
    REQUIRE(std::sscanf(output.c_str() + tool, "tool point: x = %lf m, y = %lf m, z = %lf m", &t.x(), &t.y(), &t.z()) == 3);
    out.tool_point = t;
  }
  return out;
}

std::string joint_list(const Eigen::VectorXd& q) {
  std::string s;
  for (Eigen::Index i = 0; i < q.size(); ++i) s += (i ? ", " : "") + format_number(q[i]);
  return s;
}

TEST_CASE("fk on every reference robot prints the library's end pose and tool point") {
  std::mt19937 rng(41);
  for (const std::string robot : {"planar2r", "scara", "puma560", "stanford", "arm7"}) {
    const Model m = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + robot + ".kin");
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd q(static_cast<Eigen::Index>(m.dof()));
      for (std::size_t j = 0; j < m.dof(); ++j)
        q[static_cast<Eigen::Index>(j)] =
            std::uniform_real_distribution<double>(m.joints[j].lower, m.joints[j].upper)(rng);
      INFO("kinsynth fk " << robot << " --q " << joint_list(q));
      const auto result = testing::run_kinsynth({"fk", robot, "--q", joint_list(q)});
      REQUIRE(result.exit_status == 0);
      INFO(result.output);
      const PrintedPose printed = read_fk_output(result.output);
      const Eigen::Isometry3d T = forward_kinematics(m, q, m.nominal_parameters());
      CHECK((printed.transform - T.matrix()).cwiseAbs().maxCoeff() < 1e-6);
      CHECK(printed.tool_point.has_value() == m.tool_point.has_value());
      if (m.tool_point) CHECK((*printed.tool_point - T * *m.tool_point).cwiseAbs().maxCoeff() < 1e-5);
    }
  }
}

TEST_CASE("fk reads units in --q and overrides a parameter with --set") {
  const auto result = testing::run_kinsynth({"fk", "planar2r", "--q", "30deg 0.5rad", "--set", "Tx2=20cm"});
  REQUIRE(result.exit_status == 0);
  // Closed form: a1 = 0.25, a2 = 0.20 (overridden), t1 = 30 deg, t12 = 30 deg + 0.5 rad.
  const double t1 = std::numbers::pi / 6, t12 = t1 + 0.5;
  const PrintedPose printed = read_fk_output(result.output);
  CHECK(std::abs(printed.transform(0, 3) - (0.25 * std::cos(t1) + 0.2 * std::cos(t12))) < 1e-6);
  CHECK(std::abs(printed.transform(1, 3) - (0.25 * std::sin(t1) + 0.2 * std::sin(t12))) < 1e-6);
  CHECK(std::abs(printed.transform(0, 0) - std::cos(t12)) < 1e-6);
  CHECK(std::abs(printed.transform(1, 0) - std::sin(t12)) < 1e-6);
}

TEST_CASE("fk --tool-point gives a point of the end frame, as a URDF without a tool point needs") {
  // planar2r at q = (30 deg, 0.5 rad): the end frame's x axis points along
  // t12, y along t12 + 90 deg; the point (0.1, 0.05, 0.02) of that frame,
  // by hand.
  const auto result = testing::run_kinsynth({"fk", "planar2r", "--q", "30deg 0.5rad", "--tool-point", "100,50,20mm"});
  REQUIRE(result.exit_status == 0);
  const double t1 = std::numbers::pi / 6, t12 = t1 + 0.5;
  const double x = 0.25 * std::cos(t1) + 0.16 * std::cos(t12), y = 0.25 * std::sin(t1) + 0.16 * std::sin(t12);
  const PrintedPose printed = read_fk_output(result.output);
  REQUIRE(printed.tool_point);
  CHECK(std::abs(printed.tool_point->x() - (x + 0.1 * std::cos(t12) - 0.05 * std::sin(t12))) < 1e-5);
  CHECK(std::abs(printed.tool_point->y() - (y + 0.1 * std::sin(t12) + 0.05 * std::cos(t12))) < 1e-5);
  CHECK(std::abs(printed.tool_point->z() - 0.02) < 1e-5);
  const auto bad = testing::run_kinsynth({"fk", "planar2r", "--q", "0 0", "--tool-point", "1,2"});
  CHECK(bad.exit_status != 0);
  CHECK(bad.output.find("--tool-point: three coordinates x,y,z expected, got 2") != std::string::npos);
}

}  // namespace
}  // namespace kinsynth
