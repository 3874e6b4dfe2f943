// The URDF pipeline of urdf_pipeline.sh (analyze, synthesize, simulate,
// identify, export --format urdf) checked by independent means: the
// exported URDF, read back with urdfdom, has the calibrated model's forward
// kinematics at random configurations, and every identified parameter lies
// within three of its standard deviations of the simulated truth.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "io/urdf_chain.hpp"
#include "kinematics/forward.hpp"
#include "parse/parser.hpp"
#include "support/shell_command.hpp"

using namespace kinsynth;

namespace {

const std::filesystem::path& pipeline_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path work = KINSYNTH_PIPELINE_SCRATCH_DIR;
    const testing::CommandResult r = testing::run_command(
        "bash " + testing::shell_quote(KINSYNTH_SOURCE_DIR "/tests/io/urdf_pipeline.sh") + " " +
        testing::shell_quote(KINSYNTH_TOOL) + " " + testing::shell_quote(KINSYNTH_SOURCE_DIR "/tests/data/urdf") + " " +
        testing::shell_quote(work.string()) + " 2>&1");
    INFO(r.output);
    REQUIRE(r.exit_status == 0);
    return work;
  }();
  return dir;
}

// The standard deviations identify writes as comments of the calibrated
// model ("#   Tx0 0.00626488 mm"), in SI units.
std::map<std::string, double> standard_deviations(const std::filesystem::path& calibrated) {
  std::ifstream in(calibrated);
  std::map<std::string, double> out;
  bool in_list = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "# standard deviations:") {
      in_list = true;
      continue;
    }
    if (!in_list || line.rfind("#   ", 0) != 0) continue;
    std::istringstream fields(line.substr(4));
    std::string name, unit;
    double value = 0;
    fields >> name >> value >> unit;
    REQUIRE((unit == "mm" || unit == "deg"));
    out[name] = unit == "mm" ? value * 1e-3 : value * std::numbers::pi / 180;
  }
  return out;
}

}  // namespace

TEST_CASE("the exported URDF reloads with the calibrated model's forward kinematics") {
  const Model calibrated = load_model(pipeline_dir() / "calibrated.kin");
  const Model exported = model_from_urdf_chain(read_urdf_chain((pipeline_dir() / "calibrated.urdf").string(), {"", "tool0"}));
  REQUIRE(exported.dof() == calibrated.dof());
  for (std::size_t j = 0; j < calibrated.dof(); ++j) CHECK(exported.joints[j].variable == calibrated.joints[j].variable);
  std::mt19937 rng(7);
  const Eigen::VectorXd p_calibrated = calibrated.nominal_parameters(), p_exported = exported.nominal_parameters();
  double worst = 0;
  for (int n = 0; n < 50; ++n) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(calibrated.dof()));
    for (std::size_t j = 0; j < calibrated.dof(); ++j)
      q[static_cast<Eigen::Index>(j)] =
          std::uniform_real_distribution<double>(calibrated.joints[j].lower, calibrated.joints[j].upper)(rng);
    const Eigen::Isometry3d a = forward_kinematics(calibrated, q, p_calibrated);
    const Eigen::Isometry3d b = forward_kinematics(exported, q, p_exported);
    worst = std::max(worst, (a.matrix() - b.matrix()).cwiseAbs().maxCoeff());
  }
  // Both are products of about 20 rotations and translations of an arm of
  // one metre, evaluated in a different factorisation: rounding is ~1e-15.
  MESSAGE("largest difference of the end frames' entries: " << worst);
  CHECK(worst < 1e-9);
  // The calibration moved the arm away from the original URDF (errors of a
  // millimetre were simulated), so the check above is not a trivial one.
  const Model original = model_from_urdf_chain(read_urdf_chain(KINSYNTH_SOURCE_DIR "/tests/data/urdf/ur5_ros.urdf", {"", "tool0"}));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(calibrated.dof()), 0.3);
  CHECK((forward_kinematics(original, q, original.nominal_parameters()).translation() -
         forward_kinematics(exported, q, p_exported).translation()).norm() > 1e-4);
}

TEST_CASE("the identified parameters lie within three standard deviations of the simulated truth") {
  const Model calibrated = load_model(pipeline_dir() / "calibrated.kin");
  const Model truth = load_model(pipeline_dir() / "truth.kin");
  const std::map<std::string, double> sigma = standard_deviations(pipeline_dir() / "calibrated.kin");
  // eq. (20) for the position rig with a tool point off every axis: 27.
  CHECK(sigma.size() == 27);
  int compared = 0;
  double worst_ratio = 0;
  for (const Parameter& p : calibrated.parameters) {
    if (p.fixed) continue;
    CAPTURE(p.name);
    REQUIRE(sigma.count(p.name) == 1);
    const Parameter* t = nullptr;
    for (const Parameter& candidate : truth.parameters)
      if (candidate.name == p.name) t = &candidate;
    REQUIRE(t != nullptr);
    double error = p.nominal - t->nominal;
    // Angles are the same modulo a turn (a file may write 180 deg as -180).
    if (p.motion.motion == Motion::Rotation) error = std::remainder(error, 2 * std::numbers::pi);
    CAPTURE(error);
    CAPTURE(sigma.at(p.name));
    CHECK(std::abs(error) < 3 * sigma.at(p.name));
    worst_ratio = std::max(worst_ratio, std::abs(error) / sigma.at(p.name));
    ++compared;
  }
  MESSAGE("largest |estimate - truth| / sigma: " << worst_ratio);
  CHECK(compared == 27);
}
