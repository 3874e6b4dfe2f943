// Axes neither parallel nor perpendicular: the rules do not apply, and the
// columns method, which serves them, takes over.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/rank.hpp"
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

TEST_CASE("a pitch a hair off 90 deg: the columns method keeps the twist, not a rotation about the joint's own axis") {
  // Ry(1.5707963), as CAD writes a right angle with 8 digits: Rx1 turns about
  // an axis 2.7e-8 rad from q1's, so with dq1 taken it adds a sliver of the
  // q1-q2 twist that Rz1 carries whole. Kept, it would leave that twist
  // 1 / 2.7e-8 times less certain; the reduced model keeps Rz1 and the
  // smallest residual of a kept column stays of order one.
  const Model pitched = parse_model(
      "robot pitched\nchain Rz(q1) [Tx]_1 Ry(1.5707963) [Rx]_1 Ry(q2) [Tx]_2 Ry(q3) [Tx]_3\n"
      "Tx1 = 0.025\nTx2 = 0.455\nTx3 = 0.4\ntool 0.03 0.02 0.12\n",
      "pitched.kin");
  SynthesisOptions o;
  o.method = SynthesisMethod::Columns;
  MeasurementSpec m;
  m.kind = MeasurementKind::Position;
  const SynthesisResult r = synthesize(pitched, m, o);
  REQUIRE(r.proof.holds());
  std::vector<std::string> names;
  for (const std::size_t k : r.reduced.free_parameters()) names.push_back(r.reduced.parameters[k].name);
  CHECK(std::find(names.begin(), names.end(), "Rz1") != names.end());
  CHECK(std::find(names.begin(), names.end(), "Rx1") == names.end());
  CHECK(r.smallest_kept_residual > 1e-2);
  // The reduced model's own conditioning: the smallest singular value of its
  // unit-scaled aggregated Jacobian, of order one, not of order 1e-8.
  const RankDecision own = decide_jacobian_rank(aggregated_jacobian(r.reduced, m, SamplingOptions{}).J);
  CHECK(own.singular_values[own.singular_values.size() - 1] > 1e-3 * own.singular_values[0]);
}
