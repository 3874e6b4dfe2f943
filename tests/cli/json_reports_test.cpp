// The --json documents of fk, identify-axes, derive and study, read back
// and compared with computations made here, independently of the tool.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <ginac/ginac.h>

#include "kinematics/forward.hpp"
#include "kinematics/jacobian.hpp"
#include "model/notation.hpp"
#include "parse/parser.hpp"
#include "tool_runner.hpp"

namespace kinsynth {
namespace {

// The numbers of the value after `"key":` (searching from `from`): one
// number, or every number of a (nested) array in order.
std::vector<double> numbers(const std::string& json, const std::string& key, std::size_t from = 0) {
  const auto at = json.find("\"" + key + "\":", from);
  REQUIRE_MESSAGE(at != std::string::npos, key);
  std::size_t i = at + key.size() + 3;
  std::vector<double> out;
  int depth = 0;
  do {
    const char c = json[i];
    if (c == '[') {
      ++depth;
      ++i;
    } else if (c == ']') {
      --depth;
      ++i;
    } else if (c == ',' || c == ' ') {
      ++i;
    } else {
      std::size_t used = 0;
      out.push_back(std::stod(json.substr(i), &used));
      i += used;
    }
  } while (depth > 0 && i < json.size());
  return out;
}

// The string values of the array after `"key":`, or the one string.
std::vector<std::string> strings(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  REQUIRE_MESSAGE(at != std::string::npos, key);
  std::vector<std::string> out;
  std::size_t i = at + key.size() + 3;
  int depth = 0;
  do {
    const char c = json[i];
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == '"') {
      const auto end = json.find('"', i + 1);
      out.push_back(json.substr(i + 1, end - i - 1));
      i = end;
    }
    ++i;
  } while (depth > 0 && i < json.size());
  return out;
}

Eigen::Vector3d vec3(const std::vector<double>& v) {
  REQUIRE(v.size() == 3);
  return {v[0], v[1], v[2]};
}

// Standard Denavit-Hartenberg: Rz(theta) Tz(d) Tx(a) Rx(alpha), per joint.
Eigen::Isometry3d dh_chain(const std::vector<std::array<double, 3>>& a_alpha_d, const Eigen::VectorXd& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < a_alpha_d.size(); ++i) {
    const auto [a, alpha, d] = a_alpha_d[i];
    T = T * Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(a, 0, d) * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX());
  }
  return T;
}

constexpr double deg = std::numbers::pi / 180;

// The maker's UR5 table (a, alpha, d), as examples/robots/ur5.kin writes it.
const std::vector<std::array<double, 3>> ur5_dh = {{0, 90 * deg, 0.089159},  {-0.425, 0, 0},
                                                   {-0.39225, 0, 0},         {0, 90 * deg, 0.10915},
                                                   {0, -90 * deg, 0.09465},  {0, 0, 0.0823}};
const Eigen::Vector3d ur5_tool(0.030, 0.020, 0.120);
const std::string ur5_file = std::string(KINSYNTH_ROBOTS_DIR) + "/ur5.kin";

TEST_CASE("fk --json on the UR5: the end frame and tool point of the maker's DH table") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd q(6);
    for (int k = 0; k < 6; ++k) q[k] = angle(rng);
    q[1] = -std::abs(q[1]);  // q2 within its limits [-180, 0] deg
    std::string list;
    for (int k = 0; k < 6; ++k) list += (k ? "," : "") + format_number(q[k]);
    const auto r = testing::run_kinsynth({"fk", ur5_file, "--q", list, "--json"});
    REQUIRE(r.exit_status == 0);
    INFO(r.output);
    const Eigen::Isometry3d T = dh_chain(ur5_dh, q);
    // Exactly the joint values given: the shortest decimal reads back.
    const std::vector<double> printed_q = numbers(r.output, "q");
    REQUIRE(printed_q.size() == 6);
    for (int k = 0; k < 6; ++k) CHECK(printed_q[static_cast<std::size_t>(k)] == q[k]);
    // Round-trip doubles, two kinematics computations: rounding (1e-15 m
    // per product over six joints of links below 1 m) stays below 1e-12.
    const std::vector<double> m = numbers(r.output, "transform");
    REQUIRE(m.size() == 16);
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) CHECK(std::abs(m[static_cast<std::size_t>(4 * row + col)] - T.matrix()(row, col)) < 1e-12);
    CHECK((vec3(numbers(r.output, "position")) - T.translation()).norm() < 1e-12);
    CHECK((vec3(numbers(r.output, "tool_point")) - T * ur5_tool).norm() < 1e-12);
    const Eigen::Vector3d w = vec3(numbers(r.output, "rotation_vector"));
    CHECK((Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() - T.linear()).cwiseAbs().maxCoeff() < 1e-9);
    const Eigen::Vector3d rpy = vec3(numbers(r.output, "rpy"));
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    CHECK((R - T.linear()).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("identify-axes --json on the UR5 seen from a tracker: the simulated axes") {
  // The tracker's frame M: the robot base seen from it, turned and moved.
  const Eigen::Isometry3d M = Eigen::Translation3d(1.2, -0.7, 0.4) *
                              Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized());
  // Each joint moved alone through five readings within its limits.
  std::string csv = "q1, q2, q3, q4, q5, q6, x, y, z\n";
  const std::vector<double> readings = {-0.9, -0.5, -0.2, -1.4, -2.0};
  for (int j = 0; j < 6; ++j)
    for (double v : readings) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
      q[j] = v;
      const Eigen::Vector3d p = M * (dh_chain(ur5_dh, q) * ur5_tool);
      for (int k = 0; k < 6; ++k) csv += format_number(q[k]) + ", ";
      csv += format_number(p.x()) + ", " + format_number(p.y()) + ", " + format_number(p.z()) + "\n";
    }
  const std::string data = testing::write_scratch_file("ur5_axes.csv", csv).string();
  const auto r = testing::run_kinsynth({"identify-axes", ur5_file, "--data", data, "--json"});
  REQUIRE(r.exit_status == 0);
  INFO(r.output);
  REQUIRE(r.output.front() == '{');
  // The true axis of joint j (at zero): z of DH frame j-1, through its
  // origin, carried into the tracker's frame.
  std::size_t from = r.output.find("\"axes\":");
  for (int j = 0; j < 6; ++j) {
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
    const std::vector<std::array<double, 3>> first(ur5_dh.begin(), ur5_dh.begin() + j);
    const Eigen::Isometry3d F = M * dh_chain(first, zero);
    const Eigen::Vector3d d = F.linear().col(2), c = F.translation();
    from = r.output.find("\"joint\":", from + 1);
    const Eigen::Vector3d point = vec3(numbers(r.output, "point", from));
    const Eigen::Vector3d direction = vec3(numbers(r.output, "direction", from));
    // Noise-free points printed to round-trip precision: the fit's
    // rounding, some 1e-12 of the 1 m lever, is far below 1e-9.
    CHECK(std::abs(std::abs(direction.dot(d)) - 1.0) < 1e-9);
    CHECK((point - c).cross(d).norm() < 1e-9);
    CHECK(numbers(r.output, "rms_residual", from).front() < 1e-9);
    // The circle's radius: the tool point's distance from the axis.
    const Eigen::Vector3d tool = M * (dh_chain(ur5_dh, zero) * ur5_tool);
    CHECK(std::abs(numbers(r.output, "radius", from).front() - (tool - c).cross(d).norm()) < 1e-9);
  }
  // The UR5's base axis is square to the shoulder's; the shoulder, elbow
  // and first wrist axes are parallel (the DH table's alphas). acos near
  // 1 keeps only half the digits, so 1e-6 there.
  std::size_t at = r.output.find("\"angles\":");
  for (const double expected : {std::numbers::pi / 2, 0.0, 0.0, std::numbers::pi / 2, std::numbers::pi / 2}) {
    at = r.output.find("\"angle\":", at + 1);
    REQUIRE(at != std::string::npos);
    CHECK(std::abs(numbers(r.output, "angle", at).front() - expected) < 1e-6);
  }
}

TEST_CASE("derive --json: the Jacobian's expressions evaluate to the finite-difference Jacobian") {
  for (const std::string robot : {"planar2r", "scara"}) {
    const auto r = testing::run_kinsynth({"derive", robot, "--json"});
    REQUIRE(r.exit_status == 0);
    INFO(r.output);
    const Model model = load_model(std::string(KINSYNTH_ROBOTS_DIR) + "/" + robot + ".kin");
    const std::vector<std::string> columns = strings(r.output, "parameters");
    const std::vector<std::string> jacobian = strings(r.output, "jacobian");
    REQUIRE(!columns.empty());
    REQUIRE(jacobian.size() == 3 * columns.size());
    // The symbols: per configuration (c_q1, s_q1, or a prismatic value)
    // and the nominal lengths, read back with GiNaC's parser.
    const std::vector<std::string> symbols = strings(r.output, "per_configuration");
    std::vector<std::string> configuration_symbols, meanings;
    for (std::size_t k = 0; k < symbols.size(); k += 4) {
      configuration_symbols.push_back(symbols[k + 1]);
      meanings.push_back(symbols[k + 3]);
    }
    std::mt19937 rng(3);
    Eigen::VectorXd q(static_cast<Eigen::Index>(model.dof()));
    for (std::size_t j = 0; j < model.dof(); ++j)
      q[static_cast<Eigen::Index>(j)] = std::uniform_real_distribution<double>(model.joints[j].lower, model.joints[j].upper)(rng);
    GiNaC::symtab table;
    GiNaC::exmap values;
    for (std::size_t k = 0; k < configuration_symbols.size(); ++k) {
      const GiNaC::symbol s(configuration_symbols[k]);
      table[configuration_symbols[k]] = s;
      // "cos(q1)", "sin(q1)" or the prismatic joint's "q3 ..." value.
      const std::string& meaning = meanings[k];
      double v = 0;
      for (std::size_t j = 0; j < model.dof(); ++j)
        if (meaning.rfind("cos(" + model.joints[j].variable + ")", 0) == 0) v = std::cos(q[static_cast<Eigen::Index>(j)]);
        else if (meaning.rfind("sin(" + model.joints[j].variable + ")", 0) == 0) v = std::sin(q[static_cast<Eigen::Index>(j)]);
        else if (meaning.rfind(model.joints[j].variable, 0) == 0) v = q[static_cast<Eigen::Index>(j)];
      values[s] = v;
    }
    const std::vector<std::string> lengths = strings(r.output, "lengths");
    // Each length {"symbol": NAME, "nominal": VALUE}: two strings.
    std::size_t at = r.output.find("\"lengths\":");
    for (std::size_t k = 0; k < lengths.size() / 3; ++k) {
      const std::string name = lengths[3 * k + 1];
      at = r.output.find("\"nominal\":", at + 1);
      const GiNaC::symbol s(name);
      table[name] = s;
      values[s] = numbers(r.output, "nominal", at).front();
    }
    GiNaC::parser read(table, true);
    // The finite-difference Jacobian of the tool point in the columns'
    // parameters; central differences with h = 1e-6 are exact to 1e-9.
    const Eigen::VectorXd p0 = model.nominal_parameters();
    const Eigen::Vector3d tool = model.tool_point.value_or(Eigen::Vector3d::Zero());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto index = model.find_parameter(columns[c]);
      REQUIRE(index.has_value());
      Eigen::VectorXd plus = p0, minus = p0;
      const double h = 1e-6;
      plus[static_cast<Eigen::Index>(*index)] += h;
      minus[static_cast<Eigen::Index>(*index)] -= h;
      const Eigen::Vector3d fd =
          (forward_kinematics(model, q, plus) * tool - forward_kinematics(model, q, minus) * tool) / (2 * h);
      for (int row = 0; row < 3; ++row) {
        const GiNaC::ex e = read(jacobian[static_cast<std::size_t>(row) * columns.size() + c]).subs(values);
        const GiNaC::ex n = GiNaC::evalf(e);
        REQUIRE(GiNaC::is_a<GiNaC::numeric>(n));
        CHECK(std::abs(GiNaC::ex_to<GiNaC::numeric>(n).to_double() - fd[row]) < 1e-8);
      }
    }
  }
}

TEST_CASE("study fig2 --json: the predicted sigmas of eq. (28) for the section-7 plans") {
  const auto r = testing::run_kinsynth({"study", "fig2", "--runs", "2", "--json"});
  REQUIRE(r.exit_status == 0);
  INFO(r.output);
  REQUIRE(r.output.front() == '{');
  // The planar arm x = x0 + a1 c1 + a2 c12, y = y0 + a1 s1 + a2 s12; the
  // columns x0 y0 dq1 a1 dq2 a2 at a1 = 0.25, a2 = 0.16 m.
  const auto predicted = [](const std::vector<std::array<double, 2>>& plan) {
    Eigen::MatrixXd J(2 * static_cast<Eigen::Index>(plan.size()), 6);
    const double a1 = 0.25, a2 = 0.16;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const double q1 = plan[i][0], q12 = plan[i][0] + plan[i][1];
      const auto row = 2 * static_cast<Eigen::Index>(i);
      J.row(row) << 1, 0, -a1 * std::sin(q1) - a2 * std::sin(q12), std::cos(q1), -a2 * std::sin(q12), std::cos(q12);
      J.row(row + 1) << 0, 1, a1 * std::cos(q1) + a2 * std::cos(q12), std::sin(q1), a2 * std::cos(q12), std::sin(q12);
    }
    return Eigen::VectorXd(0.2e-3 * (J.transpose() * J).inverse().diagonal().cwiseSqrt());
  };
  std::vector<std::array<double, 2>> known, proposed;
  for (double a : {0.0, 30.0, 60.0, 90.0})
    for (double b : {0.0, 30.0, 60.0, 90.0}) known.push_back({a * deg, b * deg});
  for (int repeat = 0; repeat < 4; ++repeat)
    for (double a : {90.0, -90.0})
      for (double b : {90.0, -90.0}) proposed.push_back({a * deg, b * deg});
  const Eigen::VectorXd sigma_known = predicted(known), sigma_proposed = predicted(proposed);
  const std::vector<std::string> expected_names = {"Tx0", "Ty0", "dq1", "Tx1", "dq2", "Tx2"};
  std::size_t from = r.output.find("\"parameters\":");
  for (std::size_t c = 0; c < expected_names.size(); ++c) {
    from = r.output.find("\"name\":", from + 1);
    REQUIRE(from != std::string::npos);
    CHECK(r.output.substr(from + 8, expected_names[c].size()) == expected_names[c]);
    const auto i = static_cast<Eigen::Index>(c);
    CHECK(std::abs(numbers(r.output, "predicted_known", from).front() - sigma_known[i]) < 1e-9 * sigma_known[i] + 1e-15);
    CHECK(std::abs(numbers(r.output, "predicted_proposed", from).front() - sigma_proposed[i]) <
          1e-9 * sigma_proposed[i] + 1e-15);
  }
}

TEST_CASE("study fig1 --json: one row per number of readings, the proposed plan never worse") {
  const auto r = testing::run_kinsynth({"study", "fig1", "--runs", "2", "--json"});
  REQUIRE(r.exit_status == 0);
  INFO(r.output);
  REQUIRE(r.output.front() == '{');
  const std::vector<double> n = numbers(r.output, "n");
  CHECK(n.front() == 5);
  std::size_t from = r.output.find("\"rows\":");
  for (int k = 5; k <= 20; ++k) {
    from = r.output.find("\"n\":", from + 1);
    REQUIRE(from != std::string::npos);
    CHECK(numbers(r.output, "n", from).front() == k);
    // The proposed plan is D-optimal: half the readings at each end spread
    // them most, so its predicted error is at most the uniform plan's.
    CHECK(numbers(r.output, "revolute_proposed", from).front() <= numbers(r.output, "revolute_known", from).front());
    CHECK(numbers(r.output, "prismatic_proposed", from).front() <= numbers(r.output, "prismatic_known", from).front());
  }
}

}  // namespace
}  // namespace kinsynth
