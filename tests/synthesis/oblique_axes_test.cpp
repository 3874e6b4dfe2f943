// Axes neither parallel nor perpendicular: the rules do not apply, and the
// columns method, which serves them, takes over.
#include <doctest/doctest.h>

#include "parse/parser.hpp"
#include "synthesis/synthesis_error.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;

namespace {

// Two revolute joints whose axes meet at 30 degrees.
Model skewed_arm() {
  return parse_model("robot skew\nchain Rz(q1) [Tx Rx]_1 Rz(q2) [Tx]_2\nTx1 = 0.3\nRx1 = 30deg\nTx2 = 0.2\n",
                     "skew.kin");
}

}  // namespace

TEST_CASE("the rules name the oblique joints; by default the columns method takes over and says why") {
  SynthesisOptions strict;
  strict.fall_back_to_columns = false;
  CHECK_THROWS_WITH_AS(synthesize(skewed_arm(), MeasurementSpec{}, strict),
                       doctest::Contains("axes of q1 and q2 are neither parallel nor perpendicular (angle 30 deg"),
                       SynthesisError);
  CHECK_THROWS_WITH_AS(synthesize(skewed_arm(), MeasurementSpec{}, strict), doctest::Contains("--method columns"),
                       SynthesisError);
  const SynthesisResult r = synthesize(skewed_arm(), MeasurementSpec{}, SynthesisOptions{});
  CHECK(r.method_used == SynthesisMethod::Columns);
  CHECK(r.fallback_reason.find("neither parallel nor perpendicular (angle 30 deg") != std::string::npos);
  CHECK(r.proof.holds());
  CHECK(r.proof.parameters == 14);  // 6 + 4r, r = 2 (paper 5.1)
}

TEST_CASE("the columns method reduces the oblique arm to the closed-form count") {
  SynthesisOptions o;
  o.method = SynthesisMethod::Columns;
  for (MeasurementKind kind : {MeasurementKind::Pose, MeasurementKind::Position, MeasurementKind::RelativePose}) {
    MeasurementSpec m;
    m.kind = kind;
    const SynthesisResult r = synthesize(skewed_arm(), m, o);
    CAPTURE(measurement_name(kind));
    CHECK(r.proof.holds());
    // Paper (20), (22) with r = 2, p = 0 and the tool point off the last axis (s = 0).
    const int expected = kind == MeasurementKind::Pose ? 14 : kind == MeasurementKind::Position ? 11 : 8;
    CHECK(r.proof.parameters == expected);
  }
}
