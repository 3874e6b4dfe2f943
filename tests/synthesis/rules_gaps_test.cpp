// Arms the rules of paper 4.1 do not reduce by themselves: a tilted tool
// adaptor and an RRRP SCARA whose roll comes before the stroke. Synthesis
// still gives a complete, irreducible model (the columns method takes over
// and says why), with the closed form's count. And a tool point close to
// the last axis: the rank never exceeds the closed form with s = 0.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include "analysis/identifiability.hpp"
#include "parse/parser.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;

namespace {

const std::string kPuma = std::string(KINSYNTH_ROBOTS_DIR) + "/puma560.kin";

MeasurementSpec position(const Eigen::Vector3d& tool) { return {MeasurementKind::Position, tool}; }

}  // namespace

TEST_CASE("a tilted tool adaptor: synthesis for position and pose rigs") {
  // PUMA-560 with a 30 deg adaptor and an offset tool point after the flange.
  Model arm = load_model(kPuma);
  const Model tilted = parse_model("chain Ry(30deg) Tx(0.02)\n", "adaptor.kin");
  for (const Factor& f : tilted.factors) arm.factors.push_back(f);
  for (const MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position}) {
    CAPTURE(measurement_name(kind));
    const SynthesisResult r = synthesize(arm, {kind, Eigen::Vector3d(0.0, 0.0, 0.1)}, SynthesisOptions{});
    CHECK(r.proof.holds());
    // Paper 5.1 and eq. (20): 6 + 4r = 30, 3 + 4r = 27 (the point is off axis 6).
    CHECK(r.proof.parameters == (kind == MeasurementKind::Pose ? 30 : 27));
    if (r.method_used == SynthesisMethod::Columns) CHECK_FALSE(r.fallback_reason.empty());
  }
}

TEST_CASE("an RRRP SCARA with the roll before the stroke and the tool point on that axis") {
  const Model scara = parse_model(
      "robot rrrp\nchain [Tz]_0 Rz(q1) [Tx]_1 Rz(q2) [Tx]_2 Rz(q3) Tz(q4)\nTz0 = 0.4\nTx1 = 0.25\nTx2 = 0.16\n"
      "limits q4 -0.2 0\ntool 0 0 -0.05\n",
      "rrrp.kin");
  const SynthesisResult r = synthesize(scara, {MeasurementKind::Position, std::nullopt}, SynthesisOptions{});
  CHECK(r.proof.holds());
  // eq. (20) with r = 3, p = 1: the prismatic joint ends the count of axes
  // through the point, s = 0, so 3 + 12 + 2 = 17.
  CHECK(r.proof.parameters == 17);
  const IdentifiabilityAnalysis a = analyze_identifiability(scara, {MeasurementKind::Position, std::nullopt});
  CHECK(a.rank() == 17);
  CHECK(a.formula.value == 17);
}

TEST_CASE("tool points 0 to 1e-3 m off the last axis: the closed form's rank or a stated warning, never above s = 0") {
  const Model puma = load_model(kPuma);
  const int bound = 3 + 4 * 6;  // eq. (20) with s = 0
  for (const double offset : {0.0, 1e-12, 1e-9, 1e-7, 1e-5, 1e-3}) {
    CAPTURE(offset);
    const IdentifiabilityAnalysis a = analyze_identifiability(puma, position({offset, 0.0, 0.1}));
    CHECK(a.rank() <= bound);
    // The closed form: s = 1 on the axis (25), s = 0 resolvably off it (27).
    if (offset >= 1e-5) {
      CHECK(a.formula.singular == 0);
      CHECK(a.rank() == bound);
      CHECK(a.warnings.empty());
    }
    if (offset <= 1e-12) CHECK(a.rank() == bound - 2);
    if (a.rank() != a.formula.value) CHECK_FALSE(a.warnings.empty());
    if (offset > 1e-12 && offset < 1e-6) {
      // Closer than the data resolve: counted as on the axis, and said so.
      CHECK(a.formula.singular == 1);
      bool stated = false;
      for (const std::string& w : a.warnings) stated = stated || w.find("closer than the data can resolve") != std::string::npos;
      CHECK(stated);
    }
    const SynthesisResult r = synthesize(puma, position({offset, 0.0, 0.1}), SynthesisOptions{});
    CHECK(r.proof.holds());
    CHECK(r.proof.parameters <= bound);
  }
}
