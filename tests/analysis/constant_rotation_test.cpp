// Constant rotations anywhere in the chain, at any angle, including those
// where the Rx Ry Rz angles of a block are singular (Ry = +-90 deg): the
// complete model still describes every deviation, so the rank is the
// paper's closed form, 6+4r+2p for the pose and 3+4r+2p-2s for the position
// (paper 5.1, eq. 20), whatever the nominal rotation.
#include <doctest/doctest.h>

#include <numbers>

#include <fmt/format.h>

#include "analysis/complete_model.hpp"
#include "analysis/identifiability.hpp"
#include "kinematics/forward.hpp"
#include "parse/parser.hpp"

using namespace kinsynth;

namespace {

// A spatial 3R arm whose tool point stays off the last axis for every
// inserted rotation (the tool's Tx(0.1) comes before it), so s = 0.
std::string bent_arm(const std::string& base, const std::string& link, const std::string& tool) {
  return fmt::format(
      "robot bent\n"
      "chain {} Rz(q1) Tz(0.3) Tx(0.1) Rx(90deg) {} Rz(q2) Tx(0.4) Ty(0.05) Rx(-30deg) Rz(q3) Tx(0.1) {}\n"
      "tool 0.05 0.02 0.1\n",
      base, link, tool);
}

}  // namespace

TEST_CASE("constant rotations of any angle about any axis, in the base, a link and the tool") {
  const std::vector<std::string> angles = {"0deg", "45deg", "89.9999999deg", "90deg", "180deg", "-90deg"};
  constexpr int r = 3;
  int analysed = 0;
  for (const char axis : {'x', 'y', 'z'}) {
    for (const std::string& angle : angles) {
      const std::string rotation = fmt::format("R{}({})", axis, angle);
      for (int place = 0; place < 3; ++place) {
        const std::string text = bent_arm(place == 0 ? rotation : "", place == 1 ? rotation : "",
                                          place == 2 ? rotation : "");
        CAPTURE(rotation);
        CAPTURE(place);
        const Model model = parse_model(text, "bent.kin");
        // The complete model reproduces the arm's forward kinematics.
        const Model complete = complete_model(model);
        for (const double q : {0.0, 0.7, -2.1}) {
          const Eigen::Vector3d qs(q, 0.5 * q + 0.3, -q);
          const Eigen::Isometry3d a = forward_kinematics(model, qs, model.nominal_parameters());
          const Eigen::Isometry3d b = forward_kinematics(complete, qs, complete.nominal_parameters());
          CHECK((a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-12);
        }
        for (const MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position}) {
          const IdentifiabilityAnalysis analysis = analyze_identifiability(model, {kind, std::nullopt});
          const int expected = kind == MeasurementKind::Pose ? 6 + 4 * r : 3 + 4 * r;
          CHECK(analysis.formula.singular == 0);
          CHECK(analysis.formula.value == expected);
          CHECK(analysis.rank() == expected);
          CHECK(analysis.decision.decisive());
          ++analysed;
        }
      }
    }
  }
  CHECK(analysed == 3 * 6 * 3 * 2);
}

TEST_CASE("a block's nominal rotation beyond Ry = 45 deg becomes a constant with zero deviations about it") {
  const Model model = parse_model("chain Rz(q1) Tx(0.2) Ry(90deg) Rz(q2) Tx(0.1)\n", "adaptor.kin");
  const Model complete = complete_model(model);
  // Block 1: Tx Ty Tz, the constant Ry(90deg), then Rx Ry Rz at zero.
  int constants = 0;
  for (const Factor& f : complete.factors)
    if (f.kind == Factor::Kind::Constant) {
      ++constants;
      CHECK(f.motion == Elementary{Motion::Rotation, Axis::Y});
      CHECK(f.value == doctest::Approx(std::numbers::pi / 2).epsilon(1e-15));
    }
  CHECK(constants == 1);
  for (const char* name : {"Rx1", "Ry1", "Rz1"}) CHECK(complete.parameters[*complete.find_parameter(name)].nominal == 0.0);
  CHECK(complete.parameters[*complete.find_parameter("Tx1")].nominal == doctest::Approx(0.2));
  // A small rotation keeps the paper's form: the angle is the parameter's nominal value.
  const Model small = complete_model(parse_model("chain Rz(q1) Tx(0.2) Ry(30deg) Rz(q2)\n", "small.kin"));
  CHECK(small.parameters[*small.find_parameter("Ry1")].nominal == doctest::Approx(std::numbers::pi / 6));
}
