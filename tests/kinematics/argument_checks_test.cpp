// Wrong vector sizes given to the numeric kinematics are caught as broken
// invariants (InternalError, naming both sizes and the source location), not
// read past the end; user errors and internal errors share the base
// kinsynth::Error but not their report.
#include <doctest/doctest.h>

#include <string>

#include "error/internal_error.hpp"
#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "model/model_error.hpp"
#include "parse/parse_error.hpp"
#include "parse/parser.hpp"

namespace kinsynth {
namespace {

const Model& planar2r() {
  static const Model model = parse_model("robot planar2r\nchain Rz(q1) [Tx]_1 Rz(q2) [Tx]_2\nTx1 = 0.25 m\nTx2 = 0.16 m\n");
  return model;
}

std::string internal_message(auto&& call) {
  try {
    call();
  } catch (const InternalError& e) {
    return e.what();
  }
  return "no InternalError";
}

TEST_CASE("wrong input sizes throw InternalError naming both sizes") {
  const Model& m = planar2r();
  const Eigen::VectorXd q2 = Eigen::VectorXd::Zero(2), q3 = Eigen::VectorXd::Zero(3);
  const Eigen::VectorXd p = m.nominal_parameters();
  const Eigen::VectorXd p_short = p.head(p.size() - 1);
  const std::string q_message = internal_message([&] { (void)forward_kinematics(m, q3, p); });
  CHECK(q_message.find("3 joint values for the 2 joints of model 'planar2r'") != std::string::npos);
  CHECK(q_message.find("generator/kinematics/forward.cpp:") != std::string::npos);
  const std::string p_message = internal_message([&] { (void)measured_pose(m, q2, p_short); });
  CHECK(p_message.find(std::to_string(p_short.size()) + " parameter values for the " + std::to_string(p.size()) +
                       " parameters") != std::string::npos);
  CHECK_THROWS_AS((void)identification_jacobian(m, q3, p, Measurement::Pose), InternalError);
  CHECK_THROWS_AS((void)joint_jacobian(m, q2, p_short, Measurement::Position), InternalError);
  std::vector<Eigen::Isometry3d> frames;
  CHECK_THROWS_AS(chain_frames(m, q3, p, frames), InternalError);
  CHECK_THROWS_AS((void)factor_value(m, m.factors.front(), q2, p_short), InternalError);
  CHECK_NOTHROW((void)forward_kinematics(m, q2, p));
}

TEST_CASE("a wrongly sized Jacobian output throws InternalError") {
  const Model& m = planar2r();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  KinematicsWorkspace ws;
  Eigen::MatrixXd too_few_rows(3, static_cast<Eigen::Index>(m.parameter_count()));
  const std::string message =
      internal_message([&] { identification_jacobian(m, q, m.nominal_parameters(), Measurement::Pose, too_few_rows, ws); });
  CHECK(message.find("is 6 x " + std::to_string(m.parameter_count()) + ", its output 3 x") != std::string::npos);
  Eigen::MatrixXd pose_joint(6, 3);
  CHECK_THROWS_AS(joint_jacobian(m, q, m.nominal_parameters(), Measurement::Pose, pose_joint, ws), InternalError);
}

TEST_CASE("user errors and internal errors are kinsynth::Error, reported differently") {
  const ParseError parse({"robot.kin", 3, 7}, "bad number '1.2.3'");
  const Error& as_error = parse;
  CHECK(as_error.diagnostic() == "robot.kin:3:7: error: bad number '1.2.3'");
  CHECK(as_error.place().file == "robot.kin");
  CHECK(as_error.place().line == 3);
  CHECK(as_error.place().column == 7);
  CHECK(as_error.exit_status() == 1);

  const ModelError model("duplicate parameter name 'Tx1'");
  CHECK(static_cast<const Error&>(model).diagnostic() == "kinsynth: error: duplicate parameter name 'Tx1'");
  CHECK(model.exit_status() == 1);

  const InputError input("too few samples", {.option = "--samples", .value = "2"});
  CHECK(input.place().option == "--samples");
  CHECK(input.place().value == "2");

  try {
    const int rows = 2;
    KINSYNTH_ASSERT_INVARIANT(rows == 3, "two rows where three are needed");
    FAIL("the invariant did not throw");
  } catch (const Error& e) {
    const std::string report = e.diagnostic();
    CHECK(report.find("kinsynth: internal error at ") == 0);
    CHECK(report.find("argument_checks_test.cpp:") != std::string::npos);
    CHECK(report.find("two rows where three are needed") != std::string::npos);
    CHECK(report.find("rows == 3") != std::string::npos);
    CHECK(report.find("please report") != std::string::npos);
    CHECK(e.exit_status() == 3);
  }
}

}  // namespace
}  // namespace kinsynth
