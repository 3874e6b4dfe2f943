// The paper's planar two-link arm (section 4): the rules give eq. (6), and
// every column-selection strategy of the table in 4.2 gives its row.
#include <doctest/doctest.h>

#include <string>

#include "parse/parser.hpp"
#include "model/notation.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;

namespace {

Model planar_arm() { return load_model(KINSYNTH_ROBOTS_DIR "/planar2r.kin"); }

SynthesisResult by_columns(const std::string& strategy) {
  SynthesisOptions o;
  o.method = SynthesisMethod::Columns;
  o.strategy = strategy;
  return synthesize(planar_arm(), MeasurementSpec{}, o);
}

}  // namespace

TEST_CASE("rules on the planar arm give the paper's model (6)") {
  const SynthesisResult r = synthesize(planar_arm(), MeasurementSpec{}, SynthesisOptions{});
  // Paper eq. (6), as printed there.
  CHECK(format_chain(r.reduced) == "[Tx Ty Tz Rx Ry]_0 Rz(q1) [Tx Rx Ry]_1 Rz(q2) [Tx Ty Rx Ry]_2");
  // 4.1: the reduction removes Rz0 and Ty1 from the step-1 model
  // [TxTyTzRxRyRz]_0 Rz(q1) [TxTyRxRy]_1 Rz(q2) [TxTyRxRy]_2; the terms the
  // step-1 model never had (Tz1 Rz1 Tz2 Rz2) are eliminated from eq. (5).
  std::vector<std::string> names;
  for (const auto& e : r.eliminated) names.push_back(e.name);
  CHECK(names == std::vector<std::string>{"Rz0", "Ty1", "Tz1", "Rz1", "Tz2", "Rz2"});
  CHECK(r.proof.holds());
  CHECK(r.proof.parameters == 14);  // paper: rank J_a = 14
  CHECK(r.numerically_completed == 0);
}

TEST_CASE("each strategy of the paper's table gives its row") {
  // Paper 4.2, the table for the planar arm; the degree sign marks a joint
  // whose offset is dropped.
  const std::pair<const char*, const char*> rows[] = {
      {"L", "[Tx Ty Tz Rx Ry]_0 Rz(q1) [Tx Rx Ry]_1 Rz(q2) [Tx Ty Rx Ry]_2"},
      {"BJL", "[Tx Ty Tz Rx Ry Rz]_0 Rz(q1)° [Tx Rx Ry]_1 Rz(q2) [Tx Ty Rx Ry]_2"},
      {"TJL", "[Tx Ty Rx Ry]_0 Rz(q1) [Tx Rx Ry]_1 Rz(q2)° [Tx Ty Tz Rx Ry Rz]_2"},
      {"R", "[Tx Ty Rx Ry]_0 Rz(q1) [Tx Rx Ry]_1 Rz(q2) [Tx Tz Rx Ry Rz]_2"},
      {"BJR", "[Tx Ty Tz Rx Ry Rz]_0 Rz(q1)° [Tx Rx Ry]_1 Rz(q2) [Tx Rx Ry Rz]_2"},
      {"TJR", "[Tx Ty Rx Ry]_0 Rz(q1) [Tx Rx Ry]_1 Rz(q2)° [Tx Ty Tz Rx Ry Rz]_2"},
  };
  for (const auto& [strategy, row] : rows) {
    CAPTURE(strategy);
    const SynthesisResult r = by_columns(strategy);
    CHECK(format_chain(r.reduced) == row);
    CHECK(r.proof.holds());
    CHECK(r.proof.parameters == 14);
  }
}

TEST_CASE("the result does not depend on the random configurations") {
  // A different seed and sample count draw other configurations; a rank
  // decided by structure, not by chance, gives the same model.
  SynthesisOptions o;
  o.method = SynthesisMethod::Columns;
  o.strategy = "BJR";
  o.sampling.seed = 12345;
  o.sampling.samples = 40;
  const SynthesisResult r = synthesize(planar_arm(), MeasurementSpec{}, o);
  CHECK(format_chain(r.reduced) == "[Tx Ty Tz Rx Ry Rz]_0 Rz(q1)° [Tx Rx Ry]_1 Rz(q2) [Tx Rx Ry Rz]_2");
}
