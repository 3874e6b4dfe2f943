// kinsynth plan and simulate, run as a user runs them: the plan file goes
// back into simulate and identify; the plan bugs stay fixed.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "io/measurement_file.hpp"
#include "parse/parser.hpp"
#include "tool_runner.hpp"

namespace kinsynth {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string scratch(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(KINSYNTH_CLI_SCRATCH_DIR) / name;
  std::filesystem::create_directories(p.parent_path());
  std::filesystem::remove(p);
  return p.string();
}

// The factors "N.NNx lower" of every axis line.
std::vector<double> axis_gains(const std::string& output) {
  std::vector<double> out;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find("(uniform): ");
    if (at == std::string::npos) continue;
    double v = 0;
    REQUIRE(std::sscanf(line.c_str() + at + 11, "%lfx lower", &v) == 1);
    out.push_back(v);
  }
  return out;
}

// A UR5-type arm, none of the built-in five, with the default +-180 deg limits.
const char* ur5 =
    "robot ur5like\n"
    "chain [Tz]_0 Rz(q1) [Rx]_1 Rz(q2) [Tx]_2 Rz(q3) [Tx Tz]_3 Rz(q4) [Rx Tz]_4 Rz(q5) [Rx Tz]_5 Rz(q6)\n"
    "Tz0 = 89.2 mm\nRx1 = 90 deg\nTx2 = -425 mm\nTx3 = -392 mm\nTz3 = 109 mm\nRx4 = 90 deg\nTz4 = 94.7 mm\n"
    "Rx5 = -90 deg\nTz5 = 82.3 mm\ntool 0 30mm 80mm\n";

}  // namespace

TEST_CASE("with +-180 deg limits the uniform plan measures distinct angles and prints sane gains") {
  // Before the fix the uniform plan measured -180, 0 and 180 deg, two of them
  // the same angle, and printed gains like 3162530901892642x.
  for (const char* robot : {"planar2r", "puma560"}) {
    CAPTURE(robot);
    const auto r = testing::run_kinsynth({"plan", robot, "--per-axis", "3"});
    INFO(r.output);
    REQUIRE(r.exit_status == 0);
    const std::vector<double> gains = axis_gains(r.output);
    REQUIRE_FALSE(gains.empty());
    for (double g : gains) {
      // Over a full turn the uniform set is itself equally spaced: both plans
      // meet eq. (26'), so the gain is 1; the D-optimal plan is never worse.
      CHECK(g >= 0.99);
      CHECK(g < 10.0);
    }
    CHECK_FALSE(contains(r.output, "no covariance"));
  }
}

TEST_CASE("the reduced SCARA model with 3 readings per axis is identifiable, as an estimation confirms") {
  const std::string reduced = scratch("scara_reduced.kin"), data = scratch("scara3.csv"), truth = scratch("scara_truth.kin");
  const auto s = testing::run_command(testing::shell_quote(KINSYNTH_TOOL) + " synthesize scara --measure position > " +
                                      testing::shell_quote(reduced));
  REQUIRE(s.exit_status == 0);
  const auto plan = testing::run_kinsynth({"plan", reduced, "--as-written", "--per-axis", "3"});
  INFO(plan.output);
  REQUIRE(plan.exit_status == 0);
  CHECK(contains(plan.output, "81 configurations"));
  CHECK(contains(plan.output, "predicted standard deviation"));
  CHECK_FALSE(contains(plan.output, "does not identify"));
  // The independent check: identification from the same 81 configurations
  // converges and recovers the simulated arm's parameters.
  const auto sim = testing::run_kinsynth(
      {"simulate", reduced, "--per-axis", "3", "--noise", "0.01mm", "--out", data, "--truth-out", truth});
  REQUIRE(sim.exit_status == 0);
  CHECK(contains(sim.output, "wrote 81 position measurements"));
  const auto id = testing::run_kinsynth({"identify", reduced, "--data", data});
  INFO(id.output);
  CHECK(id.exit_status == 0);
  CHECK(contains(id.output, "\nconverged"));
}

TEST_CASE("plan synthesises the reduced model first, so the README's PUMA plan has a covariance") {
  const auto r = testing::run_kinsynth({"plan", "puma560", "--per-axis", "4"});
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  CHECK(contains(r.output, "reduced model: "));
  CHECK(contains(r.output, "predicted standard deviation"));
  CHECK_FALSE(contains(r.output, "redundant"));
}

TEST_CASE("--max-configurations is applied before any per-axis plan is computed") {
  const auto r = testing::run_kinsynth({"plan", "puma560", "--per-axis", "100000"});
  INFO(r.output);
  CHECK(r.exit_status == 1);
  CHECK(contains(r.output, "--max-configurations 20000"));
  CHECK_FALSE(contains(r.output, "Axis plans"));
}

TEST_CASE("simulate --per-axis refuses a product plan that overflows or exceeds its limit") {
  // 2000^6 = 6.4e19 overflows a 64-bit count: before the fix this wrote 0
  // measurements and exited 0.
  const std::string out = scratch("overflow.csv");
  for (const char* n : {"2000", "7"}) {
    CAPTURE(n);
    const auto r = testing::run_kinsynth({"simulate", "puma560", "--per-axis", n, "--max-configurations", "100000",
                                          "--out", out});
    INFO(r.output);
    CHECK(r.exit_status == 1);
    CHECK(contains(r.output, "more than --max-configurations 100000"));
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

TEST_CASE("plan --poses on a UR5-type arm: the plan file is read back by simulate and identify") {
  const std::string model = testing::write_scratch_file("ur5like.kin", ur5).string();
  const std::string reduced = scratch("ur5_reduced.kin"), plan = scratch("ur5_plan.csv"), data = scratch("ur5_data.csv"),
                    truth = scratch("ur5_truth.kin");
  REQUIRE(testing::run_command(testing::shell_quote(KINSYNTH_TOOL) + " synthesize " + testing::shell_quote(model) +
                               " --measure position > " + testing::shell_quote(reduced))
              .exit_status == 0);
  const auto r = testing::run_kinsynth({"plan", reduced, "--as-written", "--poses", "40", "--candidates", "600",
                                        "--per-axis", "2", "--out", plan});
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  CHECK(contains(r.output, "greedy D-optimal start: 40 poses"));
  CHECK(contains(r.output, "wrote the plan's 40 poses"));
  const Model m = load_model(reduced);
  const Eigen::MatrixXd q = load_configurations(m, plan);
  CHECK(q.cols() == 40);
  CHECK(q.rows() == 6);
  // The plan's poses are within the joint limits.
  for (Eigen::Index j = 0; j < q.rows(); ++j) {
    CHECK(q.row(j).minCoeff() >= m.joints[static_cast<std::size_t>(j)].lower);
    CHECK(q.row(j).maxCoeff() <= m.joints[static_cast<std::size_t>(j)].upper);
  }
  const auto sim = testing::run_kinsynth(
      {"simulate", reduced, "--plan", plan, "--noise", "0.01mm", "--out", data, "--truth-out", truth});
  INFO(sim.output);
  REQUIRE(sim.exit_status == 0);
  const MeasurementTable t = load_measurements(m, data);
  CHECK((t.observations.configurations - q).cwiseAbs().maxCoeff() == 0.0);  // exactly the plan's poses
  const auto id = testing::run_kinsynth({"identify", reduced, "--data", data});
  INFO(id.output);
  CHECK(id.exit_status == 0);
  CHECK(contains(id.output, "\nconverged"));
}

TEST_CASE("plan --poses for a camera: every chosen pose is in view, as simulate then measures it") {
  // A camera 1.8 m in front of the PUMA-560 (its base along the optical
  // axis, base z up in the image): a 50 deg field of view, the marker or
  // the target turned at most 40 deg from the line of sight, 1.0-2.6 m away.
  const std::vector<std::string> rig = {"--measure", "relative-pose", "--placement", "0.1m,0.2m,1.8m,-90deg,0deg,0deg"};
  for (const bool on_flange : {false, true}) {
    CAPTURE(on_flange);
    const std::string plan = scratch(on_flange ? "camera_on_flange_plan.csv" : "camera_plan.csv");
    const std::string data = scratch(on_flange ? "camera_on_flange_data.csv" : "camera_data.csv");
    std::vector<std::string> args = {"plan", "puma560", "--poses", "30", "--field-of-view", "50deg", "--max-tilt",
                                     "40deg", "--distance", "1.0m,2.6m", "--out", plan};
    args.insert(args.end(), rig.begin(), rig.end());
    if (on_flange) args.push_back("--inverse-poses");
    const auto planned = testing::run_kinsynth(args);
    INFO(planned.output);
    REQUIRE(planned.exit_status == 0);
    CHECK(contains(planned.output, " candidates in view (of "));
    // The plan measured without noise or errors: each row is the marker in
    // the camera's frame, or with --inverse-poses the target in it.
    std::vector<std::string> sim = {"simulate", "puma560", "--plan", plan, "--noise", "0mm", "--orientation-noise", "0deg",
                                    "--length-error", "0mm", "--angle-error", "0deg", "--out", data};
    sim.insert(sim.end(), rig.begin(), rig.end());
    if (on_flange) sim.push_back("--inverse-poses");
    REQUIRE(testing::run_kinsynth(sim).exit_status == 0);
    const Model puma = parse_model(testing::run_kinsynth({"show", "puma560"}).output, "puma560.kin");
    const MeasurementTable table = load_measurements(puma, data);
    REQUIRE(table.observations.measured.cols() == 30);
    for (Eigen::Index i = 0; i < 30; ++i) {
      const Eigen::Vector3d p = table.observations.measured.col(i).head<3>();
      const Eigen::Vector3d r = table.observations.measured.col(i).tail<3>();
      const Eigen::Vector3d z = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix().col(2);
      CAPTURE(i);
      // 1e-9: the file's rounding.
      CHECK(p.norm() >= 1.0 - 1e-9);
      CHECK(p.norm() <= 2.6 + 1e-9);
      CHECK(std::acos(p.normalized().z()) <= 25 * std::numbers::pi / 180 + 1e-9);
      CHECK(std::acos(std::abs(z.dot(p.normalized()))) <= 40 * std::numbers::pi / 180 + 1e-9);
    }
  }
  // What a view needs, and where it does not apply.
  const auto no_place = testing::run_kinsynth({"plan", "puma560", "--measure", "relative-pose", "--poses", "10",
                                               "--field-of-view", "50deg"});
  CHECK(no_place.exit_status == 1);
  CHECK(contains(no_place.output, "give the rig's nominal --placement"));
  const auto absolute = testing::run_kinsynth({"plan", "puma560", "--measure", "pose", "--poses", "10", "--max-tilt",
                                               "30deg", "--placement", "0,0,1,0,0,0"});
  CHECK(absolute.exit_status == 1);
  CHECK(contains(absolute.output, "for a rig at an unknown place"));
  const auto no_poses = testing::run_kinsynth({"plan", "puma560", "--max-tilt", "30deg"});
  CHECK(no_poses.exit_status == 1);
  CHECK(contains(no_poses.output, "choose among the candidates of --poses N"));
  const auto blind = testing::run_kinsynth({"plan", "puma560", "--measure", "relative-pose", "--poses", "10",
                                            "--placement", "0m,0m,-3m,0deg,0deg,0deg", "--field-of-view", "20deg"});
  CHECK(blind.exit_status == 1);
  CHECK(contains(blind.output, "random configurations are in view, fewer than --poses 10"));
}

TEST_CASE("plan --poses with a candidate file and every criterion, also for a relative rig") {
  const std::string candidates = scratch("scara_candidates.csv");
  // 150 reachable poses of the SCARA in the measurement-file format; x, y, z
  // columns are allowed and ignored.
  std::string text = "# reachable poses\nq1, q2, q3, q4, x, y, z\n";
  for (int i = 0; i < 150; ++i)
    text += std::to_string(-2.4 + 0.032 * i) + ", " + std::to_string(std::sin(0.7 * i) * 2.2) + ", " +
            std::to_string(-0.19 * (0.5 + 0.5 * std::cos(1.3 * i))) + ", " + std::to_string(std::cos(0.9 * i) * 3) +
            ", 0, 0, 0\n";
  testing::write_scratch_file("scara_candidates.csv", text);
  for (const char* measure : {"position", "relative-position"}) {
    for (const char* criterion : {"d", "a", "e"}) {
      CAPTURE(measure);
      CAPTURE(criterion);
      const auto r = testing::run_kinsynth({"plan", "scara", "--measure", measure, "--poses", "20", "--candidates",
                                            candidates, "--criterion", criterion, "--per-axis", "2"});
      INFO(r.output);
      CHECK(r.exit_status == 0);
      CHECK(contains(r.output, std::string("criterion ") + criterion));
      CHECK(contains(r.output, "no exchange improves"));
    }
  }
  const auto bad = testing::run_kinsynth({"plan", "scara", "--poses", "20", "--criterion", "q"});
  CHECK(bad.exit_status == 1);
  CHECK(contains(bad.output, "--criterion: unknown criterion 'q'"));
  const auto few = testing::run_kinsynth({"plan", "scara", "--poses", "200", "--candidates", candidates});
  CHECK(few.exit_status == 1);
  CHECK(contains(few.output, "150 poses, fewer than --poses 200"));
}

}  // namespace kinsynth

namespace kinsynth {

TEST_CASE("study fig2 and fig1 write their table, CSV and gnuplot SVG") {
  const std::filesystem::path dir = std::filesystem::path(KINSYNTH_CLI_SCRATCH_DIR) / "study";
  std::filesystem::remove_all(dir);
  for (const char* which : {"fig1", "fig2"}) {
    CAPTURE(which);
    const auto r = testing::run_kinsynth({"study", which, "--runs", "5", "--out", dir.string()});
    INFO(r.output);
    REQUIRE(r.exit_status == 0);
    const std::filesystem::path svg = dir / (std::string(which) + ".svg");
    REQUIRE(std::filesystem::exists(svg));
    CHECK(std::filesystem::file_size(svg) > 1000);
    CHECK(std::filesystem::exists(dir / (std::string(which) + ".csv")));
  }
  const auto bad = testing::run_kinsynth({"study", "fig3"});
  CHECK(bad.exit_status == 1);
  CHECK(bad.output.find("unknown study 'fig3'") != std::string::npos);
}

TEST_CASE("derive prints the determinant and its conditions, as text and LaTeX") {
  const auto r = testing::run_kinsynth({"derive", "planar2r", "--normalise"});
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  CHECK(r.output.find("det(J_a^T J_a) = ") != std::string::npos);
  CHECK(r.output.find("sum(c_q2) = 0") != std::string::npos);
  const auto latex = testing::run_kinsynth({"derive", "planar2r", "--normalise", "--latex"});
  CHECK(latex.exit_status == 0);
  CHECK(latex.output.find("\\begin{align}") != std::string::npos);
  const auto big = testing::run_kinsynth({"derive", "puma560"});
  CHECK(big.exit_status == 1);
  CHECK(big.output.find("more than 10") != std::string::npos);
}

}  // namespace kinsynth
