// The paper's one-link prismatic examples: position-only measurements (5.4)
// and relative measurements (5.5, eq. 23).
#include <doctest/doctest.h>

#include "parse/parser.hpp"
#include "model/notation.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;

namespace {

Model one_prismatic_link() { return parse_model("robot slide\nchain Tx(q1)\nlimits q1 0 0.5\n", "slide.kin"); }

SynthesisResult rules_for(MeasurementKind kind) {
  MeasurementSpec m;
  m.kind = kind;
  return synthesize(one_prismatic_link(), m, SynthesisOptions{});
}

}  // namespace

TEST_CASE("one prismatic link, full pose: the complete non-redundant model of 5.4") {
  // Paper 5.4: [Ty0 Tz0 Rx0 Ry0 Rz0] Tx(q1) [Ry1 Rz1], N = 6 + 2p = 8.
  const SynthesisResult r = rules_for(MeasurementKind::Pose);
  CHECK(format_chain(r.reduced) == "[Ty Tz Rx Ry Rz]_0 Tx(q1) [Ry Rz]_1");
  CHECK(r.proof.holds());
  CHECK(r.proof.parameters == 8);
}

TEST_CASE("one prismatic link, position only: the virtual link removes Rx0") {
  // Paper 5.4: ... Tx(q1) Rx(v) -> [Ty0 Tz0 Ry0 Rz0] Tx(q1), N_p = 3 + 2p = 5.
  const SynthesisResult r = rules_for(MeasurementKind::Position);
  CHECK(format_chain(r.reduced) == "[Ty Tz Ry Rz]_0 Tx(q1)");
  CHECK(r.proof.holds());
  CHECK(r.proof.parameters == 5);
  CHECK(r.numerically_completed == 0);
}

TEST_CASE("one prismatic link, relative pose: base and joint offset go to the measuring frame") {
  // Paper eq. (23): [Tx0 Ty0 Tz0 Rx0 Ry0 Rz0]° Tx(q1)° [Ry1 Rz1], N_r = 2p = 2.
  // The base terms have zero nominal values, so here they leave the chain.
  const SynthesisResult r = rules_for(MeasurementKind::RelativePose);
  CHECK(format_chain(r.reduced) == "Tx(q1)° [Ry Rz]_1");
  CHECK(r.proof.holds());
  CHECK(r.proof.parameters == 2);
  CHECK(r.proof.measuring_frame_rank == 6);
}
