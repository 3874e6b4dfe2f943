// Measurement data and option values as users bring them: a unit written
// once at the end of a list, files in millimetres and degrees, trackers'
// column names, point ids, quaternions; and the refusals.
#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "model/notation.hpp"
#include "tool_runner.hpp"

namespace kinsynth {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The numbers after `"key":[` in a JSON text, up to the closing bracket.
std::vector<double> json_numbers(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":[");
  REQUIRE(at != std::string::npos);
  std::vector<double> out;
  std::istringstream in(json.substr(at + key.size() + 4, json.find(']', at) - at - key.size() - 4));
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stod(item));
  return out;
}

// The numbers of every data line of a comma-separated measurement file
// written in SI units (comments and the header skipped).
std::vector<std::vector<double>> data_rows(const std::string& text) {
  std::istringstream rows(text);
  std::string line;
  std::vector<std::vector<double>> out;
  while (std::getline(rows, line)) {
    if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0]))) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream values(line);
    out.emplace_back();
    for (double v = 0; values >> v;) out.back().push_back(v);
  }
  return out;
}

// The "estimate" values of identify --json, in order.
std::vector<double> estimates(const std::string& json) {
  std::vector<double> out;
  for (auto at = json.find("\"estimate\":"); at != std::string::npos; at = json.find("\"estimate\":", at + 1))
    out.push_back(std::stod(json.substr(at + 11)));
  return out;
}

// The reduced model of `robot` for `measure`, written to the scratch directory.
std::string reduced_model(const std::string& robot, const std::string& measure) {
  const auto syn = testing::run_kinsynth({"synthesize", robot, "--measure", measure});
  REQUIRE(syn.exit_status == 0);
  const std::string name = std::filesystem::path(robot).stem().string();  // a built-in's name, or a file's
  return testing::write_scratch_file(name + "_" + measure + "_reduced.kin", syn.output.substr(0, syn.output.find("kinsynth:")))
      .string();
}

void check_same_estimates(const std::string& a, const std::string& b) {
  const std::vector<double> x = estimates(a), y = estimates(b);
  REQUIRE(x.size() == y.size());
  REQUIRE(x.size() > 2);
  // Both read the same simulated values, once in SI and once scaled by
  // 1e3 or 180/pi and back: a few roundings apart (1e-16 relative), which
  // moves the estimates by far less than 1e-9 (m or rad).
  for (std::size_t i = 0; i < x.size(); ++i) CHECK(std::abs(x[i] - y[i]) < 1e-9);
}

}  // namespace

TEST_CASE("a unit at the end of a value list applies to every value") {
  const auto si = testing::run_kinsynth({"analyze", "puma560", "--tool-point", "0.02,0.01,0.05", "--json"});
  const auto mm = testing::run_kinsynth({"analyze", "puma560", "--tool-point", "20,10,50mm", "--json"});
  REQUIRE(si.exit_status == 0);
  REQUIRE(mm.exit_status == 0);
  const std::vector<double> p = json_numbers(mm.output, "tool_point");
  REQUIRE(p.size() == 3);
  CHECK(p[0] == doctest::Approx(0.02));
  CHECK(p[1] == doctest::Approx(0.01));
  CHECK(p[2] == doctest::Approx(0.05));
  CHECK(json_numbers(si.output, "tool_point") == p);
  // Joint values: 90 deg on every joint of the planar arm, as written once.
  const auto once = testing::run_kinsynth({"fk", "planar2r", "--q", "90,90deg"});
  const auto each = testing::run_kinsynth({"fk", "planar2r", "--q", "90deg,90deg"});
  REQUIRE(once.exit_status == 0);
  CHECK(once.output == each.output);
}

TEST_CASE("a list mixing values with and without units is refused, never read as metres") {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"analyze", "puma560", "--tool-point", "20,10mm,50mm"},
           {"analyze", "puma560", "--tool-point", "20mm,10,50mm"},
           {"fk", "planar2r", "--q", "30deg,0.5"},
       }) {
    CAPTURE(args[3]);
    const auto r = testing::run_kinsynth(args);
    CHECK(r.exit_status == 1);
    CHECK(has(r.output, "mixes values with and without units"));
  }
  // A zero needs no unit.
  CHECK(testing::run_kinsynth({"analyze", "puma560", "--tool-point", "0,0,50mm"}).exit_status == 0);
  // The placement holds lengths and angles: one trailing unit cannot serve both.
  const std::string data = testing::write_scratch_file("placement_plan.csv", "q1, q2\n0, 0\n1, 1\n").string();
  const auto placement = testing::run_kinsynth({"simulate", "planar2r", "--plan", data, "--measure", "relative-position",
                                                "--placement", "1,2,3,0,0,145deg", "--out",
                                                (testing::write_scratch_file("unused.csv", "").string() + ".out")});
  CHECK(placement.exit_status == 1);
  CHECK(has(placement.output, "must be a length"));
}

TEST_CASE("simulate writes millimetres, degrees, point ids and quaternions that identify reads") {
  const std::string dir = testing::write_scratch_file("data_input.keep", "").parent_path().string();
  const std::string si = dir + "/pose_si.csv", mm = dir + "/pose_mm.csv";
  const std::string model = reduced_model("puma560", "pose");
  const std::vector<std::string> common = {"simulate", model, "--configurations", "60", "--measure", "pose",
                                           "--noise", "0.01mm", "--seed", "4", "--force"};
  std::vector<std::string> a = common, b = common;
  a.insert(a.end(), {"--out", si});
  b.insert(b.end(), {"--out", mm, "--units", "mm deg", "--orientation", "quaternion", "--point-ids"});
  REQUIRE(testing::run_kinsynth(a).exit_status == 0);
  REQUIRE(testing::run_kinsynth(b).exit_status == 0);
  const std::string text = read_file(mm);
  CHECK(has(text, "# units: mm deg\npoint, q1, q2, q3, q4, q5, q6, x, y, z, qw, qx, qy, qz\n1, "));
  // Without the map, the point column is refused with its place.
  const auto unmapped = testing::run_kinsynth({"identify", model, "--data", mm});
  CHECK(unmapped.exit_status == 1);
  CHECK(has(unmapped.output, "pose_mm.csv:3:1: error: unknown column 'point'"));
  // The same measurements, once in SI with rotation vectors and once in
  // mm/deg with quaternions and ids: the same estimates.
  const auto from_si = testing::run_kinsynth({"identify", model, "--data", si, "--json"});
  const auto from_mm = testing::run_kinsynth({"identify", model, "--data", mm, "--columns", "point=ignore", "--json"});
  REQUIRE(from_si.exit_status == 0);
  REQUIRE(from_mm.exit_status == 0);
  check_same_estimates(from_si.output, from_mm.output);
}

TEST_CASE("simulate --tool-point measures that point of the end frame, as a URDF without a tool point needs") {
  const std::string out = testing::write_scratch_file("tool_point_sim.keep", "").parent_path().string() + "/tool.csv";
  // Noise and geometry errors zero: the file holds the nominal arm's point.
  const auto sim = testing::run_kinsynth({"simulate", "planar2r", "--configurations", "5", "--tool-point", "0.1,0.05,0.02",
                                          "--noise", "0mm", "--length-error", "0mm", "--angle-error", "0deg",
                                          "--out", out, "--force"});
  REQUIRE(sim.exit_status == 0);
  int checked = 0;
  for (const std::vector<double>& row : data_rows(read_file(out))) {
    REQUIRE(row.size() == 5);
    const double q1 = row[0], q2 = row[1], x = row[2], y = row[3], z = row[4];
    // planar2r (a1 = 0.25 m, a2 = 0.16 m) and the point (0.1, 0.05, 0.02)
    // of its end frame, by hand; 1e-9 covers the file's 12 significant digits.
    const double t12 = q1 + q2;
    CHECK(std::abs(x - (0.25 * std::cos(q1) + 0.26 * std::cos(t12) - 0.05 * std::sin(t12))) < 1e-9);
    CHECK(std::abs(y - (0.25 * std::sin(q1) + 0.26 * std::sin(t12) + 0.05 * std::cos(t12))) < 1e-9);
    CHECK(std::abs(z - 0.02) < 1e-9);
    ++checked;
  }
  CHECK(checked == 5);
}

TEST_CASE("simulate --orientation-noise: a camera's orientation noise apart from its position noise") {
  const std::string out = testing::write_scratch_file("orientation_noise.keep", "").parent_path().string() + "/cam.csv";
  // No position noise and no geometry errors: the positions are the
  // nominal arm's, and the orientations are off by the noise alone.
  const auto sim = testing::run_kinsynth({"simulate", "planar2r", "--measure", "pose", "--configurations", "300",
                                          "--noise", "0mm", "--orientation-noise", "0.02deg", "--length-error", "0mm",
                                          "--angle-error", "0deg", "--seed", "5", "--out", out, "--force"});
  REQUIRE(sim.exit_status == 0);
  const std::string text = read_file(out);
  CHECK(has(text, "noise 0 m, 0.00034906585039886"));
  int checked = 0;
  double squares = 0;
  for (const std::vector<double>& row : data_rows(text)) {
    REQUIRE(row.size() == 8);
    const double q1 = row[0], q2 = row[1], x = row[2], y = row[3], rx = row[5], ry = row[6], rz = row[7];
    // planar2r (a1 = 0.25 m, a2 = 0.16 m), by hand.
    const double t12 = q1 + q2;
    CHECK(std::abs(x - (0.25 * std::cos(q1) + 0.16 * std::cos(t12))) < 1e-12);
    CHECK(std::abs(y - (0.25 * std::sin(q1) + 0.16 * std::sin(t12))) < 1e-12);
    const Eigen::Vector3d r(rx, ry, rz);
    const Eigen::Matrix3d measured = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
    squares += std::pow(Eigen::AngleAxisd(measured * Eigen::AngleAxisd(-t12, Eigen::Vector3d::UnitZ())).angle(), 2);
    ++checked;
  }
  REQUIRE(checked == 300);
  // A rotation of sigma per axis: its angle's mean square is 3 sigma^2; over
  // 300 poses the RMS has a sampling error of about 1/sqrt(1800) = 2.4 %.
  const double sigma = 0.02 * std::numbers::pi / 180;
  CHECK(std::sqrt(squares / checked) == doctest::Approx(std::sqrt(3.0) * sigma).epsilon(0.1));
  // A position rig has no orientation to add noise to.
  const auto refused = testing::run_kinsynth({"simulate", "planar2r", "--configurations", "3", "--orientation-noise",
                                              "0.02deg", "--out", out, "--force"});
  CHECK(refused.exit_status == 1);
  CHECK(has(refused.output, "--orientation-noise: the rig measures positions only"));
}

// The value of parameter `name` in a model file ("NAME = value" lines).
double model_value(const std::string& model_text, const std::string& name) {
  const auto at = model_text.find("\n" + name + " = ");
  REQUIRE(at != std::string::npos);
  return std::stod(model_text.substr(at + name.size() + 4));
}

TEST_CASE("--inverse-poses: a camera on the flange reports the target in its frame; simulate writes, identify reads it") {
  const std::string dir = testing::write_scratch_file("inverse_poses.keep", "").parent_path().string();
  // The planar arm without noise or errors, by hand: the end frame is
  // Rz(t) at (x, y, 0), so the base seen from it is Rz(-t) at
  // -Rz(-t) (x, y, 0).
  const std::string planar = dir + "/planar_inverse.csv";
  REQUIRE(testing::run_kinsynth({"simulate", "planar2r", "--measure", "pose", "--configurations", "20", "--noise", "0mm",
                                 "--orientation-noise", "0deg", "--length-error", "0mm", "--angle-error", "0deg",
                                 "--inverse-poses", "--out", planar, "--force"})
              .exit_status == 0);
  int checked = 0;
  for (const std::vector<double>& row : data_rows(read_file(planar))) {
    REQUIRE(row.size() == 8);
    const double q1 = row[0], q2 = row[1], x = row[2], y = row[3], z = row[4], rx = row[5], ry = row[6], rz = row[7];
    const double t = q1 + q2, ex = 0.25 * std::cos(q1) + 0.16 * std::cos(t), ey = 0.25 * std::sin(q1) + 0.16 * std::sin(t);
    CHECK(std::abs(x + (std::cos(t) * ex + std::sin(t) * ey)) < 1e-12);
    CHECK(std::abs(y + (-std::sin(t) * ex + std::cos(t) * ey)) < 1e-12);
    CHECK(std::abs(z) < 1e-12);
    CHECK(std::abs(rx) + std::abs(ry) < 1e-12);
    CHECK(std::abs(std::remainder(rz + t, 2 * std::numbers::pi)) < 1e-12);
    ++checked;
  }
  CHECK(checked == 20);

  // The PUMA-560 with a camera on the flange and the target at an unknown
  // place: its noise (0.05 mm, 0.01 deg) is in the camera's frame. Read
  // inverted, the estimates are the simulated truth to within 5 sigma.
  const std::string reduced = reduced_model("puma560", "relative-pose"), data = dir + "/camera.csv";
  const std::string truth = dir + "/camera_truth.kin";
  REQUIRE(testing::run_kinsynth({"simulate", reduced, "--measure", "relative-pose", "--placement",
                                 "-0.7m,0.2m,0.1m,5deg,-3deg,40deg", "--configurations", "60", "--noise", "0.05mm",
                                 "--orientation-noise", "0.01deg", "--inverse-poses", "--seed", "9", "--out", data,
                                 "--truth-out", truth, "--force"})
              .exit_status == 0);
  CHECK(has(read_file(data), "; inverse poses (the measuring frame in the end frame)"));
  const auto fit = testing::run_kinsynth(
      {"identify", reduced, "--data", data, "--measure", "relative-pose", "--inverse-poses", "--json"});
  REQUIRE(fit.exit_status == 0);
  const std::string truth_text = read_file(truth);
  int compared = 0;
  for (auto at = fit.output.find("{\"name\":\""); at != std::string::npos; at = fit.output.find("{\"name\":\"", at + 1)) {
    const std::string name = fit.output.substr(at + 9, fit.output.find('"', at + 9) - at - 9);
    const std::string entry = fit.output.substr(at, fit.output.find('}', at) - at);
    if (has(entry, "\"placement\":true")) continue;
    const double estimate = std::stod(entry.substr(entry.find("\"estimate\":") + 11));
    const double sigma = std::stod(entry.substr(entry.find("\"sigma\":") + 8));
    CAPTURE(name);
    CHECK(std::abs(estimate - model_value(truth_text, name)) < 5 * sigma);
    ++compared;
  }
  CHECK(compared > 20);
  // Read as written, the same file is no relative-pose rig, and the warning
  // says which option reads it (the units warning, meaningless here, is not
  // given).
  const auto as_written = testing::run_kinsynth({"identify", reduced, "--data", data, "--measure", "relative-pose", "--json"});
  const auto rms_after = [](const std::string& json) { return std::stod(json.substr(json.find("\"rms_after\":") + 12)); };
  if (as_written.exit_status == 0) CHECK(rms_after(as_written.output) > 100 * rms_after(fit.output));
  CHECK(has(as_written.output, "the poses register with the model far better inverted"));
  CHECK(has(as_written.output, "read the file with --inverse-poses"));
  CHECK_FALSE(has(as_written.output, "units may be wrong"));
  CHECK_FALSE(has(fit.output, "far better inverted"));

  // Positions cannot be inverted, and per-row sigmas do not carry over.
  const std::string positions = dir + "/planar_positions.csv";
  REQUIRE(testing::run_kinsynth({"simulate", "planar2r", "--configurations", "5", "--out", positions, "--force"}).exit_status == 0);
  const auto refused = testing::run_kinsynth({"identify", "planar2r", "--data", positions, "--inverse-poses"});
  CHECK(refused.exit_status == 1);
  CHECK(has(refused.output, "planar_positions.csv:2:1: error: --inverse-poses: the file measures positions only"));
  const std::string with_sigmas = testing::write_scratch_file(
      "inverse_sigmas.csv", "q1, q2, x, y, z, rx, ry, rz, sigma_p, sigma_r\n0, 0, 0.41, 0, 0, 0, 0, 0, 1e-4, 1e-4\n").string();
  const auto sigmas = testing::run_kinsynth({"validate", "planar2r", "--data", with_sigmas, "--inverse-poses"});
  CHECK(sigmas.exit_status == 1);
  CHECK(has(sigmas.output, "inverse_sigmas.csv:1:30: error: column sigma_p with --inverse-poses"));
  const auto simulated = testing::run_kinsynth({"simulate", "planar2r", "--configurations", "3", "--inverse-poses",
                                                "--out", positions, "--force"});
  CHECK(simulated.exit_status == 1);
  CHECK(has(simulated.output, "--inverse-poses: the rig measures positions only"));
}

TEST_CASE("identify: the file's units and --units must agree; both say the same as a unit on every value") {
  const std::string dir = testing::write_scratch_file("units.keep", "").parent_path().string();
  const std::string reduced = reduced_model("planar2r", "position"), data = dir + "/planar_mm.csv";
  REQUIRE(testing::run_kinsynth({"simulate", reduced, "--configurations", "30", "--noise", "0.01mm", "--units", "mm,deg",
                                 "--out", data, "--force"})
              .exit_status == 0);
  const auto declared = testing::run_kinsynth({"identify", reduced, "--data", data, "--json"});
  const auto agreed = testing::run_kinsynth({"identify", reduced, "--data", data, "--units", "deg mm", "--json"});
  REQUIRE(declared.exit_status == 0);
  REQUIRE(agreed.exit_status == 0);
  check_same_estimates(agreed.output, declared.output);
  const auto conflict = testing::run_kinsynth({"identify", reduced, "--data", data, "--units", "m"});
  CHECK(conflict.exit_status == 1);
  CHECK(has(conflict.output, "planar_mm.csv:2:10: error: the file declares mm but --units says m"));
  const auto bad = testing::run_kinsynth({"identify", reduced, "--data", data, "--units", "mm furlong"});
  CHECK(bad.exit_status == 1);
  CHECK(has(bad.output, "--units: 'furlong' is not a unit"));
  // The same file with its declaration removed reads as metres: the scale
  // warning names the units.
  std::string text = read_file(data);
  text.erase(text.find("# units: mm deg\n"), 16);
  const std::string undeclared = testing::write_scratch_file("planar_undeclared.csv", text).string();
  const auto wrong = testing::run_kinsynth({"identify", reduced, "--data", undeclared});
  CHECK(has(wrong.output, "units may be wrong"));
  // Declared on the command line instead: the same estimates as declared in the file.
  const auto by_option = testing::run_kinsynth({"identify", reduced, "--data", undeclared, "--units", "mm deg", "--json"});
  REQUIRE(by_option.exit_status == 0);
  check_same_estimates(by_option.output, declared.output);
}

}  // namespace kinsynth

namespace kinsynth {

TEST_CASE("validate --json: per-pose errors whose mean, RMS and maximum are the stated ones") {
  const std::string dir = testing::write_scratch_file("validate_json.keep", "").parent_path().string();
  const std::string model = reduced_model("puma560", "position"), data = dir + "/validate_json.csv";
  REQUIRE(testing::run_kinsynth({"simulate", model, "--configurations", "25", "--measure", "position", "--seed", "7",
                                 "--out", data, "--force"})
              .exit_status == 0);
  const auto r = testing::run_kinsynth({"validate", model, "--data", data, "--json"});
  REQUIRE(r.exit_status == 0);
  CHECK(has(r.output, "\"poses\":25"));
  CHECK(has(r.output, "\"name\":\"model\""));
  const std::vector<double> e = json_numbers(r.output, "position_errors");
  REQUIRE(e.size() == 25);
  double sum = 0, squares = 0, largest = 0;
  long worst = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    sum += e[i];
    squares += e[i] * e[i];
    if (e[i] > largest) largest = e[i], worst = static_cast<long>(i) + 1;
  }
  const auto field = [&](const std::string& key) {
    const auto at = r.output.find("\"" + key + "\":", r.output.find("\"position\":{"));
    REQUIRE(at != std::string::npos);
    return std::stod(r.output.substr(at + key.size() + 3));
  };
  // The errors are printed with 17 digits: the statistics agree to rounding.
  CHECK(field("mean") == doctest::Approx(sum / 25).epsilon(1e-12));
  CHECK(field("rms") == doctest::Approx(std::sqrt(squares / 25)).epsilon(1e-12));
  CHECK(field("max") == largest);
  CHECK(field("worst_pose") == static_cast<double>(worst));
  // The simulated arm is off nominal by about a millimetre: the errors are
  // of that order, not zero and not metres.
  CHECK(largest > 1e-4);
  CHECK(largest < 0.05);
}

}  // namespace kinsynth

namespace kinsynth {

TEST_CASE("plan --poses --json: the plan on stdout, its text on stderr, sigmas linear in the noise (eq. 28)") {
  const std::string dir = testing::write_scratch_file("plan_json.keep", "").parent_path().string();
  const auto plan = [&](const std::string& sigma) {
    return testing::run_command(std::string(KINSYNTH_TOOL) + " plan planar2r --poses 8 --sigma " + sigma +
                                " --json 2>" + dir + "/plan_json.err");
  };
  const auto a = plan("0.2mm"), b = plan("0.4mm");
  REQUIRE(a.exit_status == 0);
  REQUIRE(b.exit_status == 0);
  CHECK(a.output.front() == '{');
  CHECK(has(read_file(dir + "/plan_json.err"), "predicted standard deviation"));
  CHECK(has(a.output, "\"name\":\"chosen\",\"poses\":8"));
  const std::vector<double> sa = json_numbers(a.output, "sigma"), sb = json_numbers(b.output, "sigma");
  REQUIRE(!sa.empty());
  REQUIRE(sa.size() == sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) CHECK(sb[i] == doctest::Approx(2 * sa[i]).epsilon(1e-12));
  // Eight poses of two joints: eight rows of two values.
  const auto at = a.output.find("\"configurations\":[");
  REQUIRE(at != std::string::npos);
  const std::string rows = a.output.substr(at);
  CHECK(std::count(rows.begin(), rows.end(), '[') == 1 + 8);
  // The per-axis plans have no JSON form: refused, not ignored.
  const auto axis = testing::run_kinsynth({"plan", "planar2r", "--json"});
  CHECK(axis.exit_status == 1);
  CHECK(has(axis.output, "--json: for plans of --poses N"));
}

}  // namespace kinsynth

namespace kinsynth {
namespace {

// `csv` (a file simulate wrote) with `extra` appended to the header and
// `row(i)` to the i-th measurement line.
std::string with_columns(const std::string& csv, const std::string& extra,
                         const std::function<std::string(int)>& row) {
  std::istringstream in(csv);
  std::string line, out;
  int index = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out += line + "\n";
    } else {
      out += line + (index < 0 ? ", " + extra : ", " + row(index)) + "\n";
      ++index;
    }
  }
  return out;
}

TEST_CASE("sigma columns weigh each coordinate by 1/sigma^2: the same fit as the equivalent weights") {
  // Row i measured with sigma_p = a_i s_p and sigma_r = a_i s_r weighs its
  // position coordinates by 1/(a_i s_p)^2 and its orientation ones by
  // 1/(a_i s_r)^2: the weight 1/a_i^2 with --position-sigma s_p and
  // --orientation-sigma s_r, up to one common factor, which leaves the
  // optimum where it is.
  const std::string dir = testing::write_scratch_file("sigma.keep", "").parent_path().string();
  const std::string ur5 = std::string(KINSYNTH_ROBOTS_DIR) + "/ur5.kin";
  const std::string model = reduced_model(ur5, "pose"), data = dir + "/ur5_pose.csv";
  REQUIRE(testing::run_kinsynth({"simulate", model, "--configurations", "40", "--measure", "pose", "--noise", "0.02mm",
                                 "--seed", "11", "--out", data, "--force"})
              .exit_status == 0);
  const std::string csv = read_file(data);
  const auto a = [](int i) { return 1.0 + (i % 4); };
  const std::string sigmas = testing::write_scratch_file("ur5_pose_sigma.csv", with_columns(csv, "sigma_p, sigma_r", [&](int i) {
                               return format_number(0.02 * a(i)) + "mm, " + format_number(0.001 * a(i)) + "deg";
                             })).string();
  const std::string weights = testing::write_scratch_file("ur5_pose_weight.csv", with_columns(csv, "weight", [&](int i) {
                                return format_number(1.0 / (a(i) * a(i)));
                              })).string();
  const auto by_sigma = testing::run_kinsynth({"identify", model, "--data", sigmas, "--json"});
  const auto by_weight = testing::run_kinsynth({"identify", model, "--data", weights, "--position-sigma", "0.02mm",
                                                "--orientation-sigma", "0.001deg", "--json"});
  const auto plain = testing::run_kinsynth({"identify", model, "--data", data, "--json"});
  REQUIRE(by_sigma.exit_status == 0);
  REQUIRE(by_weight.exit_status == 0);
  REQUIRE(plain.exit_status == 0);
  check_same_estimates(by_sigma.output, by_weight.output);
  // ... and the sigmas matter: unweighted, the estimates differ by far more.
  const std::vector<double> x = estimates(by_sigma.output), y = estimates(plain.output);
  REQUIRE(x.size() == y.size());
  double largest = 0;
  for (std::size_t i = 0; i < x.size(); ++i) largest = std::max(largest, std::abs(x[i] - y[i]));
  CHECK(largest > 1e-7);
}

TEST_CASE("sigma columns: position data take sigma_p alone; bad sigmas are refused at their place") {
  const std::string dir = testing::write_scratch_file("sigma_p.keep", "").parent_path().string();
  const std::string model = reduced_model("puma560", "position"), data = dir + "/puma_position.csv";
  REQUIRE(testing::run_kinsynth({"simulate", model, "--configurations", "40", "--noise", "0.02mm", "--seed", "12",
                                 "--out", data, "--force"})
              .exit_status == 0);
  const std::string csv = read_file(data);
  const auto sigma = [](int i) { return 0.01 * (1 + i % 3); };  // mm
  const std::string sigmas = testing::write_scratch_file("puma_sigma.csv", with_columns(csv, "sigma_p", [&](int i) {
                               return format_number(sigma(i)) + "mm";
                             })).string();
  const std::string weights = testing::write_scratch_file("puma_weight.csv", with_columns(csv, "weight", [&](int i) {
                                return format_number(1.0 / (sigma(i) * sigma(i)));
                              })).string();
  const auto by_sigma = testing::run_kinsynth({"identify", model, "--data", sigmas, "--json"});
  const auto by_weight = testing::run_kinsynth({"identify", model, "--data", weights, "--json"});
  REQUIRE(by_sigma.exit_status == 0);
  REQUIRE(by_weight.exit_status == 0);
  check_same_estimates(by_sigma.output, by_weight.output);

  // A zero sigma on the third row, named with its column.
  std::string zero = with_columns(csv, "sigma_p", [&](int i) { return i == 2 ? std::string("0mm") : std::string("0.01mm"); });
  const std::string bad = testing::write_scratch_file("puma_sigma_zero.csv", zero).string();
  const auto refused = testing::run_kinsynth({"identify", model, "--data", bad});
  CHECK(refused.exit_status == 1);
  const auto line_start = zero.find('\n', zero.find('\n', zero.find('\n', zero.find("q1")) + 1) + 1) + 1;
  const auto column = zero.find(", 0mm", line_start) - line_start + 3;
  CHECK(has(refused.output, "puma_sigma_zero.csv:5:" + std::to_string(column) + ": error: sigma_p must be positive, got '0'"));
  // sigma_r belongs to pose data; a length is no angle.
  const auto rotation = testing::run_kinsynth(
      {"identify", model, "--data",
       testing::write_scratch_file("puma_sigma_r.csv", with_columns(csv, "sigma_p, sigma_r", [](int) { return std::string("0.01mm, 0.001deg"); })).string()});
  CHECK(rotation.exit_status == 1);
  CHECK(has(rotation.output, "column sigma_r: the file measures positions only"));
  const auto unit = testing::run_kinsynth(
      {"identify", model, "--data",
       testing::write_scratch_file("puma_sigma_deg.csv", with_columns(csv, "sigma_p", [](int) { return std::string("0.01deg"); })).string()});
  CHECK(unit.exit_status == 1);
  CHECK(has(unit.output, "this column holds lengths"));
  // Per-row sigmas and --position-sigma would weigh twice.
  const auto twice = testing::run_kinsynth({"identify", model, "--data", sigmas, "--position-sigma", "0.01mm"});
  CHECK(twice.exit_status == 1);
  CHECK(has(twice.output, "gives each row's sigma_p already"));
}

}  // namespace
}  // namespace kinsynth

namespace kinsynth {
namespace {

TEST_CASE("blank-separated files: an ignored value of several tokens is refused naming its column") {
  const std::string text = "stamp q1 q2 x y z\nP12 0.1 0.2 0.3 0.1 0\n12:04:31 0.3 0.2 0.3 0.1 0\n";
  const std::string data = testing::write_scratch_file("blank_stamp.txt", text).string();
  const auto r = testing::run_kinsynth({"validate", "planar2r", "--data", data, "--columns", "stamp=ignore"});
  CHECK(r.exit_status == 1);
  CHECK(has(r.output, "blank_stamp.txt:3:1: error: column 'stamp' is ignored, but in a blank-separated file"));
  CHECK(has(r.output, "':' continues it; separate the columns with commas"));
  // The same rows with commas: the ignored field may hold anything.
  std::string commas = text;
  for (char& c : commas)
    if (c == ' ') c = ',';
  const std::string comma_data = testing::write_scratch_file("comma_stamp.csv", commas).string();
  CHECK(testing::run_kinsynth({"validate", "planar2r", "--data", comma_data, "--columns", "stamp=ignore"}).exit_status == 0);
}

}  // namespace
}  // namespace kinsynth
