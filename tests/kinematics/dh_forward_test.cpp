// Forward kinematics of models given as DH tables, against the textbook
// link-matrix product (dh_by_hand.hpp) and against poses worked out by hand.
//
// Tolerance 1e-12: the chains multiply at most 28 elementary transforms with
// entries of size <= 1 and lengths below 1 m, so both computations round at
// the 1e-15 level; 1e-12 leaves three orders of margin while any wrong
// factor, sign or order shows as an error of the size of a link (1e-2..1).
#include <doctest/doctest.h>

#include <numbers>
#include <random>
#include <sstream>

#include "dh_by_hand.hpp"
#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "parse/parser.hpp"
#include "model/notation.hpp"
#include "support/random_model.hpp"

namespace kinsynth {
namespace {

using testing::DhLink;
constexpr double deg = std::numbers::pi / 180.0;
constexpr double tolerance = 1e-12;

Model robot(const std::string& name) { return load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + name + ".kin"); }

// PUMA-560 as the specification gives it (not read from the model file).
const std::vector<DhLink> puma_table = {
    {true, 0, 90 * deg, 0, 0},       {true, 0.4318, 0, 0, 0},    {true, 0.0203, -90 * deg, 0.15005, 0},
    {true, 0, 90 * deg, 0.4318, 0},  {true, 0, -90 * deg, 0, 0}, {true, 0, 0, 0, 0}};
const std::vector<DhLink> stanford_table = {
    {true, 0, -90 * deg, 0.412, 0}, {true, 0, 90 * deg, 0.154, 0}, {false, 0, 0, 0, -90 * deg},
    {true, 0, -90 * deg, 0, 0},     {true, 0, 90 * deg, 0, 0},     {true, 0, 0, 0.263, 0}};
const std::vector<DhLink> arm7_table = {
    {true, 0, -90 * deg, 0.34, 0}, {true, 0, 90 * deg, 0, 0},  {true, 0, 90 * deg, 0.40, 0},
    {true, 0, -90 * deg, 0, 0},    {true, 0, -90 * deg, 0.40, 0}, {true, 0, 90 * deg, 0, 0},
    {true, 0, 0, 0.126, 0}};

Eigen::VectorXd joints(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

void check_pose(const Eigen::Isometry3d& actual, const Eigen::Matrix4d& expected, double tol = tolerance) {
  INFO("actual:\n" << actual.matrix() << "\nexpected:\n" << expected);
  CHECK((actual.matrix() - expected).cwiseAbs().maxCoeff() < tol);
}

TEST_CASE("PUMA-560 poses worked out by hand") {
  const Model m = robot("puma560");
  const Eigen::VectorXd p = m.nominal_parameters();
  // q = 0: Rx(90) from link 1 and Rx(-90) from link 3 cancel, and so do
  // links 4 and 5; the origin collects a2 + a3 along x, d3 along the
  // rotated z (= -y) and d4 along z.
  {
    const Eigen::Isometry3d T = forward_kinematics(m, Eigen::VectorXd::Zero(6), p);
    check_pose(T, [] {
      Eigen::Matrix4d e = Eigen::Matrix4d::Identity();
      e.topRightCorner<3, 1>() << 0.4521, -0.15005, 0.4318;
      return e;
    }());
    CHECK((T * m.tool_point_or_origin() - Eigen::Vector3d(0.4521, -0.15005, 0.5318)).norm() < tolerance);
  }
  // q1 = 90 deg turns the whole arm about the base z axis: (x, y, z) -> (-y, x, z).
  {
    const Eigen::Isometry3d T = forward_kinematics(m, joints({90 * deg, 0, 0, 0, 0, 0}), p);
    Eigen::Matrix4d e = Eigen::Matrix4d::Identity();
    e.topLeftCorner<3, 3>() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    e.topRightCorner<3, 1>() << 0.15005, 0.4521, 0.4318;
    check_pose(T, e);
  }
  // q2 = 90 deg turns everything after joint 2 about joint 2's axis, the
  // base -y axis through the origin: R = Ry(-90), (x, y, z) -> (-z, y, x).
  {
    const Eigen::Isometry3d T = forward_kinematics(m, joints({0, 90 * deg, 0, 0, 0, 0}), p);
    Eigen::Matrix4d e = Eigen::Matrix4d::Identity();
    e.topLeftCorner<3, 3>() << 0, 0, -1, 0, 1, 0, 1, 0, 0;
    e.topRightCorner<3, 1>() << -0.4318, -0.15005, 0.4521;
    check_pose(T, e);
    CHECK((T * m.tool_point_or_origin() - Eigen::Vector3d(-0.5318, -0.15005, 0.4521)).norm() < tolerance);
  }
}

void check_against_standard_dh(const Model& m, const std::vector<DhLink>& table, std::mt19937& rng) {
  std::vector<Eigen::VectorXd> configurations = {Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dof()))};
  for (int i = 0; i < 20; ++i) configurations.push_back(testing::random_joint_values(m, rng));
  for (const Eigen::VectorXd& q : configurations) {
    INFO("q = " << q.transpose());
    check_pose(forward_kinematics(m, q, m.nominal_parameters()), testing::standard_dh_chain(table, q));
  }
}

TEST_CASE("DH robots match the textbook link-matrix product at many configurations") {
  std::mt19937 rng(11);
  SUBCASE("PUMA-560") { check_against_standard_dh(robot("puma560"), puma_table, rng); }
  SUBCASE("Stanford arm") { check_against_standard_dh(robot("stanford"), stanford_table, rng); }
  SUBCASE("7-DOF arm") { check_against_standard_dh(robot("arm7"), arm7_table, rng); }
}

// The model's parameters are the DH values themselves (Tx_i = a_i,
// Rx_i = alpha_i, Tz_i = d_i, dq_i = theta_i), so forward kinematics at
// non-nominal values must equal the product for the changed table.
TEST_CASE("PUMA-560 at perturbed parameter values matches the perturbed DH table") {
  const Model m = robot("puma560");
  std::mt19937 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd p = testing::perturbed_parameters(m, rng, 0.02);
    std::vector<DhLink> table = puma_table;
    for (std::size_t i = 0; i < table.size(); ++i) {
      const std::string link = std::to_string(i + 1);
      table[i].a = p[static_cast<Eigen::Index>(*m.find_parameter("Tx" + link))];
      table[i].alpha = p[static_cast<Eigen::Index>(*m.find_parameter("Rx" + link))];
      table[i].d = p[static_cast<Eigen::Index>(*m.find_parameter("Tz" + link))];
      table[i].theta = p[static_cast<Eigen::Index>(*m.find_parameter("dq" + link))];
    }
    const Eigen::VectorXd q = testing::random_joint_values(m, rng);
    check_pose(forward_kinematics(m, q, p), testing::standard_dh_chain(table, q));
  }
}

// Standard link i is Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); regrouping the
// product as [Tx(a_{i-1}) Rx(alpha_{i-1})] Rz(theta_i) Tz(d_i), and using
// that Tx and Rx commute, gives a modified table whose row i carries
// a_{i-1}, alpha_{i-1}, d_i, theta_i, with a_0 = alpha_0 = 0 and the last
// Tx(a_n) Rx(alpha_n) left over as constants at the end of the chain.
std::string modified_table_text(const std::vector<DhLink>& standard) {
  std::ostringstream s;
  s << "dh modified\n";
  for (std::size_t i = 0; i < standard.size(); ++i) {
    const double a = i == 0 ? 0.0 : standard[i - 1].a;
    const double alpha = i == 0 ? 0.0 : standard[i - 1].alpha;
    s << "  q" << i + 1 << (standard[i].revolute ? " R " : " P ") << format_number(a) << ' ' << format_number(alpha)
      << ' ' << format_number(standard[i].d) << ' ' << format_number(standard[i].theta) << '\n';
  }
  s << "end\nchain Tx(" << format_number(standard.back().a) << ") Rx(" << format_number(standard.back().alpha)
    << ")\n";
  return s.str();
}

std::string standard_table_text(const std::vector<DhLink>& standard) {
  std::ostringstream s;
  s << "dh standard\n";
  for (std::size_t i = 0; i < standard.size(); ++i)
    s << "  q" << i + 1 << (standard[i].revolute ? " R " : " P ") << format_number(standard[i].a) << ' '
      << format_number(standard[i].alpha) << ' ' << format_number(standard[i].d) << ' '
      << format_number(standard[i].theta) << '\n';
  s << "end\n";
  return s.str();
}

// The modified table of the same arm, by the textbook modified link matrices.
std::vector<DhLink> modified_links(const std::vector<DhLink>& standard) {
  std::vector<DhLink> out = standard;
  for (std::size_t i = 0; i < standard.size(); ++i) {
    out[i].a = i == 0 ? 0.0 : standard[i - 1].a;
    out[i].alpha = i == 0 ? 0.0 : standard[i - 1].alpha;
  }
  return out;
}

void check_standard_equals_modified(const std::vector<DhLink>& table, std::mt19937& rng, const std::string& tool) {
  const Model standard = parse_model(standard_table_text(table) + tool, "<standard>");
  const Model modified = parse_model(modified_table_text(table) + tool, "<modified>");
  const std::vector<DhLink> modified_table = modified_links(table);
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd q = testing::random_joint_values(standard, rng);
    INFO("q = " << q.transpose());
    const Eigen::Isometry3d Ts = forward_kinematics(standard, q, standard.nominal_parameters());
    const Eigen::Isometry3d Tm = forward_kinematics(modified, q, modified.nominal_parameters());
    // The frames coincide, so the whole end pose agrees, and so does a
    // point fixed to the last link.
    check_pose(Tm, Ts.matrix());
    const MeasuredPose ps = measured_pose(standard, q, standard.nominal_parameters());
    const MeasuredPose pm = measured_pose(modified, q, modified.nominal_parameters());
    CHECK((ps.position - pm.position).norm() < tolerance);
    // and the modified model equals the textbook modified link product
    // followed by the leftover Tx(a_n) Rx(alpha_n).
    const Eigen::Matrix4d by_hand = testing::modified_dh_chain(modified_table, q) *
                                    testing::standard_dh_matrix(table.back().a, table.back().alpha, 0, 0);
    check_pose(Tm, by_hand);
  }
}

TEST_CASE("standard and modified DH tables of the same arm give the same end pose") {
  std::mt19937 rng(13);
  SUBCASE("PUMA-560") { check_standard_equals_modified(puma_table, rng, "tool 0 0 0.1\n"); }
  SUBCASE("Stanford arm, with a prismatic joint") {
    check_standard_equals_modified(stanford_table, rng, "tool 0.02 0 0.05\n");
  }
  SUBCASE("random tables with revolute and prismatic rows") {
    std::uniform_real_distribution<double> length(-0.5, 0.5), angle(-std::numbers::pi, std::numbers::pi);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<DhLink> table(static_cast<std::size_t>(1 + trial % 7));
      for (DhLink& l : table) l = {rng() % 3 != 0, length(rng), angle(rng), length(rng), angle(rng)};
      check_standard_equals_modified(table, rng, "tool 0.1 -0.05 0.2\n");
    }
  }
}

}  // namespace
}  // namespace kinsynth
