// URDF files read with urdfdom against the same robots written by hand in
// the model language: the forward kinematics agree at random configurations
// and the analysis finds the same rank; bad files are refused with a message
// naming the joint or link.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/identifiability.hpp"
#include "kinematics/forward.hpp"
#include "same_kinematics.hpp"
#include "parse/parser.hpp"
#include "io/urdf_chain.hpp"

using namespace kinsynth;
using kinsynth::testing::largest_difference;

namespace {

const std::string kData = std::string(KINSYNTH_SOURCE_DIR) + "/tests/data/urdf/";

Model urdf_model(const std::string& file, const UrdfChainOptions& options = {}) {
  return model_from_urdf_chain(read_urdf_chain(kData + file, options));
}


std::string error_of(const std::string& file, const UrdfChainOptions& options = {}) {
  try {
    (void)urdf_model(file, options);
  } catch (const UrdfError& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("the reference robots as URDF: same forward kinematics, limits and analysis as their model files") {
  std::mt19937 rng(7);
  for (const std::string robot : {"planar2r", "scara", "puma560", "stanford", "arm7"}) {
    CAPTURE(robot);
    const Model kin = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + robot + ".kin");
    const Model urdf = urdf_model(robot + ".urdf");
    CHECK(urdf.name == robot);
    CHECK(largest_difference(kin, urdf, rng) < 1e-12);
    for (std::size_t j = 0; j < kin.dof(); ++j) {
      CHECK(urdf.joints[j].variable == kin.joints[j].variable);
      CHECK(urdf.joints[j].type == kin.joints[j].type);
      CHECK(urdf.joints[j].lower == doctest::Approx(kin.joints[j].lower).epsilon(1e-15));
      CHECK(urdf.joints[j].upper == doctest::Approx(kin.joints[j].upper).epsilon(1e-15));
    }
    // A URDF has no tool point: the rig's is given, the same for both.
    const Eigen::Vector3d tool = kin.tool_point_or_origin() + Eigen::Vector3d(0.01, 0.02, 0.0);
    for (const MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position}) {
      const IdentifiabilityAnalysis a = analyze_identifiability(kin, {kind, tool});
      const IdentifiabilityAnalysis b = analyze_identifiability(urdf, {kind, tool});
      CHECK(a.rank() == b.rank());
      CHECK(b.rank() == b.formula.value);
    }
  }
}

TEST_CASE("a manufacturer-style UR URDF: joints about +-y, pitch 1.570796325, fixed frames folded") {
  std::mt19937 rng(11);
  const Model kin = load_model(kData + "ur5_ros.kin");
  const Model urdf = urdf_model("ur5_ros.urdf", {"world", "tool0"});
  CHECK(urdf.dof() == 6);
  CHECK(largest_difference(kin, urdf, rng) < 1e-12);
  CHECK(urdf.joints[0].variable == "shoulder_pan_joint");
  CHECK(urdf.joints[5].variable == "wrist_3_joint");
  // continuous: a full turn either way
  CHECK(urdf.joints[5].lower == doctest::Approx(-std::numbers::pi));
  CHECK(urdf.joints[1].upper == doctest::Approx(6.28318530718));
  // Pose rank 6 + 4r = 30; with a tool point off the last axis, 3 + 4r = 27.
  const Eigen::Vector3d tool(0.02, 0.03, 0.1);
  for (const MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position}) {
    const IdentifiabilityAnalysis a = analyze_identifiability(kin, {kind, tool});
    const IdentifiabilityAnalysis b = analyze_identifiability(urdf, {kind, tool});
    const int expected = kind == MeasurementKind::Pose ? 30 : 27;
    CHECK(a.rank() == expected);
    CHECK(b.rank() == expected);
  }
  // The default base is the root; several leaves need --tip.
  CHECK(contains(error_of("ur5_ros.urdf"), "leaf links ('base', 'ee_link', 'tool0')"));
  // A sub-chain.
  CHECK(urdf_model("ur5_ros.urdf", {"upper_arm_link", "wrist_2_link"}).dof() == 3);
}

TEST_CASE("bad URDFs and chains are refused, naming the joint or link") {
  CHECK(contains(error_of("bad/missing_link.urdf"), "missing_link.urdf: not a valid URDF"));
  CHECK(contains(error_of("bad/missing_link.urdf"), "link2"));
  CHECK(contains(error_of("bad/loop.urdf"), "loop.urdf: not a valid URDF"));
  CHECK(contains(error_of("bad/self_parent.urdf"), "self_parent.urdf: joint 'j2' closes a loop: link 'a'"));
  CHECK(contains(error_of("bad/unknown_type.urdf"), "j1"));
  CHECK(contains(error_of("bad/mimic.urdf"), "joint 'finger_joint' mimics joint 'j1'"));
  CHECK(contains(error_of("bad/floating.urdf"), "joint 'free_base' is floating"));
  CHECK(contains(error_of("ur5_ros.urdf", {"world", "elbow"}), "no link 'elbow'"));
  CHECK(contains(error_of("ur5_ros.urdf", {"tool0", "base_link"}), "no chain from 'tool0' to 'base_link'"));
  CHECK(contains(error_of("ur5_ros.urdf", {"ee_link", "tool0"}), "no chain from 'ee_link' to 'tool0'"));
  CHECK(contains(error_of("ur5_ros.urdf", {"world", "base_link"}), "has no moving joint"));
  CHECK(contains(error_of("no_such_file.urdf"), "cannot open"));
}

TEST_CASE("a URDF that is not UTF-8 is refused at its line and column, before the XML parser reads it") {
  const auto refusal = [](const std::string& xml) {
    try {
      parse_urdf_chain(xml, "t.urdf");
    } catch (const UrdfError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // Text that stops inside a two-byte character (what made TinyXML read
  // past the end of its buffer), a stray continuation byte, a NUL.
  const std::string head = "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"";
  CHECK(refusal(head + "\xD2") == "t.urdf:3:15: not a valid URDF: invalid UTF-8: byte 0xD2");
  CHECK(refusal(head + "\x80\"/>\n</robot>\n") ==
        "t.urdf:3:15: not a valid URDF: invalid UTF-8: byte 0x80 (a continuation byte without a lead byte)");
  CHECK(refusal(head + std::string(1, '\0') + "\"/>\n</robot>\n") ==
        "t.urdf:3:15: not a valid URDF: a NUL byte in the text");
  // Well-formed multi-byte text reaches urdfdom, which judges the rest.
  CHECK(contains(refusal(head + "\xC3\xA9\"/>\n</robot>\n"), "t.urdf: not a valid URDF"));
}

TEST_CASE("oblique and negative axes: A R(q) A^-1 reproduces the URDF's motion") {
  const std::string xml = R"(<?xml version="1.0"?>
<robot name="oblique">
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.3 -1.2 2.0"/><axis xyz="0.3 -0.5 0.8"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/>
    <origin xyz="0.0 0.4 0.0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="j3" type="continuous"><parent link="c"/><child link="d"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/><axis xyz="-1 0 0"/></joint>
</robot>)";
  const UrdfChain chain = parse_urdf_chain(xml, "oblique.urdf");
  const Model model = model_from_urdf_chain(chain);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d q(std::uniform_real_distribution<double>(-2, 2)(rng),
                            std::uniform_real_distribution<double>(0, 0.5)(rng),
                            std::uniform_real_distribution<double>(-3, 3)(rng));
    // The URDF's own semantics, by hand: origin, then the motion about the axis.
    Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
    for (std::size_t k = 0; k < 3; ++k) expected = expected * joint_transform(chain.joints[k], q[static_cast<Eigen::Index>(k)]);
    const Eigen::Isometry3d got = forward_kinematics(model, q, model.nominal_parameters());
    CHECK((got.matrix() - expected.matrix()).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("an axis with a huge component is normalised without overflow, and a non-finite axis is refused") {
  const auto one_joint = [](const std::string& axis) {
    return "<?xml version=\"1.0\"?><robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
           "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
           "<origin xyz=\"0.3 0 0\"/><axis xyz=\"" +
           axis + "\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
  };
  // (1e308, 0, 1) has length 1e308 (its square overflows): the unit axis is
  // (1, 0, 1e-308), i.e. x to every printed digit.
  const UrdfChain chain = parse_urdf_chain(one_joint("1e308 0 1"), "huge.urdf");
  REQUIRE(chain.joints.size() == 1);
  CHECK((chain.joints[0].axis - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  const Model model = model_from_urdf_chain(chain);
  const double q = 0.7;
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.translation() = Eigen::Vector3d(0.3, 0, 0);
  expected.linear() = Eigen::AngleAxisd(q, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Isometry3d got = forward_kinematics(model, Eigen::VectorXd::Constant(1, q), model.nominal_parameters());
  CHECK((got.matrix() - expected.matrix()).cwiseAbs().maxCoeff() < 1e-12);

  const auto refusal = [&](const std::string& axis) {
    try {
      parse_urdf_chain(one_joint(axis), "axis.urdf");
    } catch (const UrdfError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(contains(refusal("0 0 0"), "axis.urdf: joint 'j1' has a zero axis"));
  CHECK(contains(refusal("1e-12 0 0"), "axis.urdf: joint 'j1' has a zero axis"));
}

TEST_CASE("a URDF's decimals read back as written, not with the ulps of the matrices they passed through") {
  // A fixed mount with a yaw of 1.5708, folded into the first joint's
  // origin: the model's chain is composed and decomposed again, which left
  // Rz(1.5708000000000002). The factors must hold the doubles that the
  // decimals in the file parse to. An angle written with all 17 digits
  // (pi / 2) has no shorter decimal to return to: atan2 of its sine and
  // cosine gives it back to an ulp or two.
  const std::string xml = R"(<?xml version="1.0"?>
<robot name="mounted">
  <link name="world"/><link name="base"/><link name="l1"/><link name="l2"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/>
    <origin xyz="0.5 0.2 0.8" rpy="0 0 1.5708"/></joint>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.0825 0 0.316" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>)";
  const Model model = model_from_urdf_chain(parse_urdf_chain(xml, "mounted.urdf"));
  std::vector<double> constants;
  for (const Factor& f : model.factors)
    if (f.kind == Factor::Kind::Constant) constants.push_back(f.value);
  const std::vector<double> written = {0.5, 0.2, 0.8 + 0.333, 1.5708, 0.0825, 0.316};
  INFO(fmt::format("{}", fmt::join(constants, " ")));
  REQUIRE(constants.size() == written.size() + 1);
  CHECK(std::vector<double>(constants.begin(), constants.end() - 1) == written);
  CHECK(std::abs(constants.back() - 1.5707963267948966) <= 2 * std::numeric_limits<double>::epsilon());
}

TEST_CASE("a right-angle flange behind a joint about -x reads back without the rounding of Euler angles near 90 deg") {
  // The wrist of an industrial arm: a joint about -x (modelled as Rz(pi)
  // Rx(q) Rz(-pi)), then a flange with rpy="0 1.5708 0". Folded, the
  // flange's rotation is Rz(pi) Ry(1.5708) = Rx(pi) Ry(-(pi - 1.5708)),
  // whose pitch is 3.7e-6 rad from 90 deg; its roll and yaw came back as
  // 3.141592653556453 and -3.3e-11. Every constant rotation is now a right
  // angle or that pitch, and the forward kinematics are the URDF's.
  const UrdfChain chain = read_urdf_chain(kData + "wrist_flange.urdf");
  const Model model = model_from_urdf_chain(chain);
  constexpr double pi = 3.141592653589793;
  for (const Factor& f : model.factors) {
    if (f.kind != Factor::Kind::Constant || f.motion.motion != Motion::Rotation) continue;
    CAPTURE(f.value);
    const bool right_angle = std::abs(f.value) == pi;
    const bool pitch = std::abs(f.value + (pi - 1.5708)) <= 4 * std::numeric_limits<double>::epsilon();
    CHECK((right_angle || pitch));
  }
  for (const double q : {-2.5, 0.0, 0.4, 3.0}) {
    const Eigen::Isometry3d expected = joint_transform(chain.joints[0], q) * joint_transform(chain.joints[1], 0.0);
    const Eigen::Isometry3d got = forward_kinematics(model, Eigen::VectorXd::Constant(1, q), model.nominal_parameters());
    CHECK((got.matrix() - expected.matrix()).cwiseAbs().maxCoeff() < 1e-15);
  }
}

TEST_CASE("pi written with 15 digits is pi: no rotation of 3e-15 rad is left in the model") {
  // xacro and URDF writers print pi as 3.14159265358979 (pi - 3.2e-15). A
  // mount turned by it above a joint about -z (modelled by a flip Rx(pi))
  // left Rx(-3.35e-15) in the chain, and Rx(-1.5707963267948928) for a
  // 15-digit pi/2.
  const std::string xml = R"(<?xml version="1.0"?>
<robot name="mount">
  <link name="base"/><link name="l1"/><link name="l2"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1535" rpy="3.14159265358979 0 0"/><axis xyz="0 0 -1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 -0.1185" rpy="-1.5707963267949 0 3.14159265358979"/><axis xyz="0 0 1"/>
    <limit lower="0.82" upper="5.46" effort="1" velocity="1"/></joint>
</robot>)";
  const UrdfChain chain = parse_urdf_chain(xml, "mount.urdf");
  const Model model = model_from_urdf_chain(chain);
  constexpr double quarter_turn = 1.5707963267948966;
  for (const Factor& f : model.factors) {
    if (f.kind != Factor::Kind::Constant || f.motion.motion != Motion::Rotation) continue;
    CAPTURE(f.value);
    CHECK(f.value / quarter_turn == std::round(f.value / quarter_turn));  // an exact multiple of pi/2
  }
  // The model moves as the URDF does, to the 3e-15 rad by which the file's
  // pi differs from pi (times lengths below 1 m).
  for (const double q1 : {-2.0, 0.5})
    for (const double q2 : {1.0, 4.0}) {
      const Eigen::Isometry3d expected = joint_transform(chain.joints[0], q1) * joint_transform(chain.joints[1], q2);
      const Eigen::Isometry3d got = forward_kinematics(model, Eigen::Vector2d(q1, q2), model.nominal_parameters());
      CHECK((got.matrix() - expected.matrix()).cwiseAbs().maxCoeff() < 2e-14);
    }
}
