// Export, then import: every format reproduces the calibrated model's
// forward kinematics to 1e-12 at random configurations. A calibrated URDF
// keeps everything of the original but the chain's joint origins.
#include <doctest/doctest.h>

#include <array>
#include <fstream>
#include <random>
#include <sstream>

#include "analysis/complete_model.hpp"
#include "kinematics/forward.hpp"
#include "same_kinematics.hpp"
#include "parse/parser.hpp"
#include "io/printer.hpp"
#include "io/dh_export.hpp"
#include "io/joint_table.hpp"
#include "io/urdf_chain.hpp"
#include "io/urdf_export.hpp"

using namespace kinsynth;
using kinsynth::testing::largest_difference;

namespace {

const std::string kData = std::string(KINSYNTH_SOURCE_DIR) + "/tests/data/urdf/";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The complete model with every parameter moved by up to 2 mm / 2 mrad: a
// calibration result with offsets and deviations in every block.
Model calibrated_from(const Model& nominal, std::mt19937& rng) {
  Model m = complete_model(nominal);
  std::uniform_real_distribution<double> error(-2e-3, 2e-3);
  for (Parameter& p : m.parameters) p.nominal += error(rng);
  return m;
}


struct Case {
  std::string file;
  UrdfChainOptions chain;
};

}  // namespace

TEST_CASE("export round trips: calibrated URDF, fresh URDF, model file and YAML joint table") {
  std::mt19937 rng(17);
  const std::vector<Case> cases = {{"planar2r.urdf", {}}, {"scara.urdf", {}},    {"puma560.urdf", {}},
                                   {"stanford.urdf", {}}, {"arm7.urdf", {}},     {"ur5_ros.urdf", {"world", "tool0"}}};
  for (const Case& c : cases) {
    CAPTURE(c.file);
    const std::string original = read_text(kData + c.file);
    const UrdfChain chain = read_urdf_chain(kData + c.file, c.chain);
    const Model calibrated = calibrated_from(model_from_urdf_chain(chain), rng);

    const std::string urdf = calibrated_urdf(original, chain, calibrated);
    const Model from_urdf = model_from_urdf_chain(parse_urdf_chain(urdf, "calibrated.urdf", c.chain));
    CHECK(largest_difference(calibrated, from_urdf, rng) < 1e-12);
    // The joint names stay those of the URDF.
    for (std::size_t j = 0; j < calibrated.dof(); ++j) CHECK(from_urdf.joints[j].variable == calibrated.joints[j].variable);

    const Model from_fresh = model_from_urdf_chain(parse_urdf_chain(model_urdf(calibrated), "fresh.urdf"));
    CHECK(largest_difference(calibrated, from_fresh, rng) < 1e-12);

    const Model from_kin = parse_model(print_model(calibrated), "calibrated.kin");
    CHECK(largest_difference(calibrated, from_kin, rng) < 1e-12);

    const Model from_yaml = parse_joint_table_yaml(joint_table_yaml(calibrated), "calibrated.yaml");
    CHECK(largest_difference(calibrated, from_yaml, rng) < 1e-12);

    // Modified DH always exists (Hayati's beta where axes are nearly parallel).
    const Model from_mdh = parse_model(modified_dh_text(calibrated), "calibrated_mdh.kin");
    CHECK(largest_difference(calibrated, from_mdh, rng) < 1e-12);
    // Standard DH: refused where nominally parallel axes are now 2 mrad
    // apart (planar2r, scara, puma560 joints 2-3), written elsewhere.
    try {
      const Model from_dh = parse_model(standard_dh_text(calibrated), "calibrated_dh.kin");
      CHECK(largest_difference(calibrated, from_dh, rng) < 1e-12);
    } catch (const DhExportError& e) {
      CHECK(std::string(e.what()).find("parallel within") != std::string::npos);
      CHECK(std::string(e.what()).find("--format mdh") != std::string::npos);
    }
    // The nominal geometry (parallel axes exactly parallel) has both tables.
    const Model nominal = model_from_urdf_chain(chain);
    CHECK(largest_difference(nominal, parse_model(standard_dh_text(nominal), "dh.kin"), rng) < 1e-12);
    CHECK(largest_difference(nominal, parse_model(modified_dh_text(nominal), "mdh.kin"), rng) < 1e-12);
  }
}

TEST_CASE("the PUMA-560's standard DH table comes back from its URDF: the manufacturer's a and d") {
  const Model puma = model_from_urdf_chain(read_urdf_chain(kData + "puma560.urdf"));
  const Model again = parse_model(standard_dh_text(puma), "puma_dh.kin");
  // Paper / examples/robots/puma560.kin: a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318.
  const auto value = [&](const char* name) { return std::abs(again.parameters[*again.find_parameter(name)].nominal); };
  CHECK(value("Tx2") == doctest::Approx(0.4318).epsilon(1e-12));
  CHECK(value("Tx3") == doctest::Approx(0.0203).epsilon(1e-12));
  CHECK(value("Tz3") == doctest::Approx(0.15005).epsilon(1e-12));
  CHECK(value("Tz4") == doctest::Approx(0.4318).epsilon(1e-12));
  CHECK(value("Tx1") < 1e-12);
  CHECK(value("Tz2") < 1e-12);
}

TEST_CASE("a calibrated URDF keeps the rest of the original") {
  std::mt19937 rng(23);
  const std::string original = read_text(kData + "ur5_ros.urdf");
  const UrdfChain chain = read_urdf_chain(kData + "ur5_ros.urdf", {"world", "tool0"});
  const Model calibrated = calibrated_from(model_from_urdf_chain(chain), rng);
  const std::string urdf = calibrated_urdf(original, chain, calibrated);
  for (const char* kept : {"<transmission name=\"shoulder_pan_trans\">", "<inertia ixx=\"0.00443\"",
                           "<cylinder radius=\"0.075\" length=\"0.038\"", "<dynamics damping=\"0.0\"",
                           "transmission_interface/SimpleTransmission", "<!-- A UR5-type arm"})
    CHECK(urdf.find(kept) != std::string::npos);
  // Joints off the chain keep their origins: the chain to ee_link differs
  // from the one to tool0 only after wrist_3_link, by the original's
  // ee_fixed_joint and tool0 joint.
  const UrdfChain to_ee = parse_urdf_chain(urdf, "calibrated.urdf", {"world", "ee_link"});
  const UrdfChain original_to_ee = read_urdf_chain(kData + "ur5_ros.urdf", {"world", "ee_link"});
  CHECK((to_ee.joints.back().origin.matrix() - original_to_ee.joints.back().origin.matrix()).cwiseAbs().maxCoeff() < 1e-15);
  CHECK(to_ee.joints.back().name == "ee_fixed_joint");
  // The original world joint before the first moving joint is kept too.
  CHECK(to_ee.joints.front().origin.matrix().isApprox(Eigen::Matrix4d::Identity()));
}

TEST_CASE("a calibrated tool block needs a fixed joint after the last moving one") {
  std::mt19937 rng(29);
  const std::string original = read_text(kData + "ur5_ros.urdf");
  const UrdfChain chain = read_urdf_chain(kData + "ur5_ros.urdf", {"world", "wrist_3_link"});
  const Model calibrated = calibrated_from(model_from_urdf_chain(chain), rng);
  try {
    (void)calibrated_urdf(original, chain, calibrated);
    FAIL("expected an error");
  } catch (const UrdfError& e) {
    CHECK(std::string(e.what()).find("no fixed joint after 'wrist_3_joint'") != std::string::npos);
  }
  // A model of other joints is refused, naming both joint lists.
  const UrdfChain whole = read_urdf_chain(kData + "ur5_ros.urdf", {"world", "tool0"});
  const UrdfChain part = read_urdf_chain(kData + "ur5_ros.urdf", {"upper_arm_link", "wrist_2_link"});
  CHECK_THROWS_WITH_AS((void)calibrated_urdf(original, whole, calibrated_from(model_from_urdf_chain(part), rng)),
                       doctest::Contains("but the model has (elbow_joint, wrist_1_joint, wrist_2_joint)"), UrdfError);
}

TEST_CASE("a calibrated URDF writes what the calibration left in place as the original wrote it") {
  // A wrist joint about -x and a flange with rpy="0 1.5708 0": a pitch
  // beyond 90 deg, which a decomposition of the matrix writes as (pi,
  // pi - 1.5708, pi), near the lock where roll and yaw carry amplified
  // rounding. The calibration moves the flange 1 mm along its z only
  // (Tz1 of the complete model, in the frame after the joint, whose z is
  // link_6's): x, y and the rpy keep their text, z is the new value.
  const std::string original = read_text(kData + "wrist_flange.urdf");
  const UrdfChain chain = parse_urdf_chain(original, "wrist.urdf");
  Model calibrated = complete_model(model_from_urdf_chain(chain));
  calibrated.parameters[*calibrated.find_parameter("Tz1")].nominal += 1e-3;
  const std::string urdf = calibrated_urdf(original, chain, calibrated);
  INFO(urdf);
  CHECK(urdf.find("xyz=\"0.12 0.03 0.051\" rpy=\"0 1.5708 0\"") != std::string::npos);
  CHECK(urdf.find("xyz=\"0.215 0 0\" rpy=\"0 0 0\"") != std::string::npos);
  std::mt19937 rng(31);
  CHECK(largest_difference(calibrated, model_from_urdf_chain(parse_urdf_chain(urdf, "calibrated.urdf")), rng) < 1e-12);
}

TEST_CASE("URDF rpy near pitch 90 deg: a yaw within its rounding of a right angle is the right angle") {
  constexpr double pi = 3.141592653589793;
  const auto rpy_rotation = [](const Eigen::Vector3d& rpy) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
  };
  // Ry(1.5708) has the principal angles (pi, pi - 1.5708, pi) (Rz(pi) Rx(pi)
  // = Ry(pi)); cos(pitch) = 3.7e-6, so roll and yaw came back 3e-11 off pi.
  const Eigen::Matrix3d flange(Eigen::AngleAxisd(1.5708, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d rpy = urdf_rpy(flange);
  CHECK(std::abs(rpy[0]) == pi);
  CHECK(std::abs(rpy[2]) == pi);
  CHECK(rpy[1] == doctest::Approx(pi - 1.5708).epsilon(1e-15));
  CHECK((rpy_rotation(rpy) - flange).cwiseAbs().maxCoeff() < 4e-15);
  for (const double offset : {1e-3, 3.7e-6, 1e-7})
    for (const double yaw : {pi / 2, -pi / 2, 0.0, 0.3}) {
      CAPTURE(offset);
      CAPTURE(yaw);
      const Eigen::Matrix3d r = rpy_rotation(Eigen::Vector3d(0.7, pi / 2 - offset, yaw));
      const Eigen::Vector3d back = urdf_rpy(r);
      CHECK((rpy_rotation(back) - r).cwiseAbs().maxCoeff() < 4e-15);
      if (yaw == 0.3)
        CHECK(back[2] == doctest::Approx(0.3).epsilon(1e-14 / offset));
      else
        CHECK(back[2] == yaw);
      CHECK(back[0] == doctest::Approx(0.7).epsilon(1e-14 / offset));
    }
}

TEST_CASE("a calibrated URDF changes the original's text only in the chain's origins") {
  // Tabs, CRLF line ends, single quotes, a comment in UTF-8, elements on one
  // line, a joint without <origin> and an <origin> without rpy: every line
  // but those holding a changed origin stays byte for byte.
  const std::string original =
      "<?xml version='1.0' encoding='UTF-8'?>\r\n"
      "<robot name='odd'>  <!-- Gelenk für die Prüfung -->\r\n"
      "\t<link name='a'/><link name='b'/><link name='c'/><link name='d'/>\r\n"
      "\t<joint name='j1' type='revolute'><parent link='a'/><child link='b'/>\r\n"
      "\t\t<axis xyz='0 0 1'/><limit lower='-2' upper='2' effort='1' velocity='1'/></joint>\r\n"
      "\t<joint name='j2' type='revolute'><parent link='b'/><child link='c'/><origin  xyz = '0.3 0 0'/><axis xyz='0 1 0'/>\r\n"
      "\t\t<limit lower='-2' upper='2' effort='1' velocity='1'/></joint>\r\n"
      "\t<joint name='tip' type='fixed'><parent link='c'/><child link='d'/>\r\n"
      "\t\t<origin xyz='0.1 0 0.05' rpy='0 0 0'/></joint>\r\n"
      "</robot>\r\n";
  const UrdfChain chain = parse_urdf_chain(original, "odd.urdf");
  std::mt19937 rng(37);
  const Model calibrated = calibrated_from(model_from_urdf_chain(chain), rng);
  const std::string urdf = calibrated_urdf(original, chain, calibrated);
  CHECK(largest_difference(calibrated, model_from_urdf_chain(parse_urdf_chain(urdf, "calibrated.urdf")), rng) < 1e-12);
  const auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  const std::vector<std::string> before = lines(original), after = lines(urdf);
  REQUIRE(before.size() == after.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    CAPTURE(after[i]);
    const bool origin_line = i == 3 || i == 5 || i == 8;  // j1 (no origin: one is added), j2, tip
    if (origin_line)
      CHECK(after[i] != before[i]);
    else
      CHECK(after[i] == before[i]);
  }
  // Around the new values the line is the original's: j1 gains an origin
  // right after its start tag, j2 keeps its spacing and quotes and gains rpy.
  CHECK(after[3].rfind("\t<joint name='j1' type='revolute'><origin xyz=\"", 0) == 0);
  CHECK(after[5].find("<origin  xyz = '") != std::string::npos);
  CHECK(after[5].find("' rpy=\"") != std::string::npos);
}

TEST_CASE("per-joint origins far from the base come out as the model's own factors, without the reach's rounding") {
  // A wrist 3 m from the base with a flange of plain translations: composed
  // factor by factor, -0.12 + 0 and -0.03 + 0 are exact, where taking the
  // flange as (frame after the last joint)^-1 (end frame) gave
  // -0.1200000000000001 (about 1e-16 per metre of reach).
  const Model model = parse_model(
      "robot reach\n"
      "chain Tx(2.5) Ty(1.7) Rz(0.3) Rz(q1) Tx(1.15) Rx(0.2) Rz(3.141592653589793) Rx(q2) Tx(-0.12) Ty(-0.03) Tz(0.05)\n",
      "reach.kin");
  const JointTable table = joint_table(model);
  REQUIRE(table.joints.size() == 2);
  CHECK(table.tool.translation() == Eigen::Vector3d(-0.12, -0.03, 0.05));
  CHECK(table.tool.linear() == Eigen::Matrix3d::Identity());
  CHECK(table.joints[1].origin.translation() == Eigen::Vector3d(1.15, 0, 0));
  CHECK(joint_table_yaml(model).find("tool: {xyz: [-0.12, -0.03, 0.05], rpy: [0, 0, 0]}") != std::string::npos);
  CHECK(model_urdf(model).find("<origin xyz=\"-0.12 -0.03 0.05\" rpy=\"0 0 0\"/>") != std::string::npos);
  std::mt19937 rng(41);
  CHECK(largest_difference(model, model_from_joint_table(table), rng) < 1e-12);
}

namespace {

// The rows of an exported DH table: a, alpha, d, theta per joint.
std::vector<std::array<double, 4>> dh_rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::array<double, 4>> rows;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("dh ", 0) == 0) inside = true;
    if (line == "end") inside = false;
    if (!inside || line.empty() || line[0] != ' ') continue;
    std::istringstream values(line);
    std::string name, type;
    std::array<double, 4> row{};
    values >> name >> type >> row[0] >> row[1] >> row[2] >> row[3];
    rows.push_back(row);
  }
  return rows;
}

void check_rows(const std::vector<std::array<double, 4>>& rows, const std::vector<std::array<double, 4>>& expected) {
  REQUIRE(rows.size() == expected.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < 4; ++k) {
      CAPTURE(i);
      CAPTURE(k);
      // Exact: the table's values carry no rounding of the frames (0.384,
      // not 0.3839999999999999; 0, not -1.9e-17).
      CHECK(rows[i][k] == expected[i][k]);
    }
}

}  // namespace

TEST_CASE("DH tables take the frames' signs from the model's own frames: the manufacturers' tables come back") {
  constexpr double h = 1.5707963267948966;  // pi / 2
  // Universal Robots' published UR5 table (a, alpha, d, theta), with
  // d6 = 0.0823 after the table as the tool.
  const Model ur5 = parse_model(read_text(std::string(KINSYNTH_SOURCE_DIR) + "/examples/robots/ur5.kin"), "ur5.kin");
  const std::string ur5_dh = standard_dh_text(ur5);
  check_rows(dh_rows(ur5_dh), {{{0, h, 0.089159, 0}},
                               {{-0.425, 0, 0, 0}},
                               {{-0.39225, 0, 0, 0}},
                               {{0, h, 0.10915, 0}},
                               {{0, -h, 0.09465, 0}},
                               {{0, 0, 0, 0}}});
  CHECK(ur5_dh.find("dh standard") < ur5_dh.find("chain Tz(0.0823)\n"));
  std::mt19937 rng(5);
  CHECK(largest_difference(ur5, parse_model(ur5_dh, "ur5_dh.kin"), rng) < 1e-12);
  // Franka Emika's modified DH table of the Panda, with d1 = 0.333 as the
  // base and the flange (d = 0.107) and hand after it. The old choice of
  // signs (a >= 0 along every common normal) gave alpha2 = +pi/2 with
  // theta2 = -pi, a5 = +0.0825 and the base turned by pi.
  const Model panda = model_from_urdf_chain(read_urdf_chain(kData + "panda_mdh.urdf"));
  const std::string panda_mdh = modified_dh_text(panda);
  check_rows(dh_rows(panda_mdh), {{{0, 0, 0, 0}},
                                  {{0, -h, 0, 0}},
                                  {{0, h, 0.316, 0}},
                                  {{0.0825, h, 0, 0}},
                                  {{-0.0825, -h, 0.384, 0}},
                                  {{0, h, 0, 0}},
                                  {{0.088, h, 0, 0}}});
  CHECK(panda_mdh.find("chain Tz(0.333)\ndh modified") != std::string::npos);
  CHECK(largest_difference(panda, parse_model(panda_mdh, "panda_mdh.kin"), rng) < 1e-12);
}
