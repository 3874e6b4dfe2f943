// Strategy strings and the column order they give.
#include <doctest/doctest.h>

#include <stdexcept>

#include "analysis/complete_model.hpp"
#include "parse/parser.hpp"
#include "synthesis/column_strategy.hpp"
#include "synthesis/synthesis_error.hpp"
#include "synthesis/synthesize.hpp"

using namespace kinsynth;

TEST_CASE("a strategy without J takes the joints first") {
  const ColumnStrategy l = parse_column_strategy("L");
  CHECK(l.joints_implied);
  CHECK(l.steps == std::vector<StrategyStep>{StrategyStep::Joints, StrategyStep::LeftToRight});
  const ColumnStrategy bjr = parse_column_strategy("BJR");
  CHECK_FALSE(bjr.joints_implied);
  CHECK(bjr.steps == std::vector<StrategyStep>{StrategyStep::Base, StrategyStep::Joints, StrategyStep::RightToLeft});
  CHECK(parse_column_strategy("Base BJL").steps.size() == 3);
}

TEST_CASE("bad strategies are refused with the offending letter") {
  CHECK_THROWS_WITH_AS(parse_column_strategy("BXL"), doctest::Contains("unknown letter 'X' at position 2"),
                       SynthesisError);
  CHECK_THROWS_WITH_AS(parse_column_strategy("LL"), doctest::Contains("'L' given twice"), SynthesisError);
  SynthesisOptions o;
  o.method = SynthesisMethod::Columns;
  o.strategy = "Base L";
  const Model arm = load_model(KINSYNTH_ROBOTS_DIR "/planar2r.kin");
  CHECK_THROWS_WITH_AS(synthesize(arm, MeasurementSpec{}, o), doctest::Contains("relative measurement"),
                       SynthesisError);
}

TEST_CASE("the order follows the letters, measuring frame first") {
  const Model complete = complete_model(load_model(KINSYNTH_ROBOTS_DIR "/planar2r.kin"));
  MeasurementSpec relative;
  relative.kind = MeasurementKind::RelativePose;
  const AggregatedJacobian a = aggregated_jacobian(complete, relative, SamplingOptions{40, 1});
  const std::vector<int> order = strategy_column_order(complete, a, parse_column_strategy("TJR"));
  std::vector<std::string> names;
  for (int c : order) names.push_back(a.column_names[static_cast<std::size_t>(c)]);
  // Measuring frame (6), tool block (6, left to right), joints (2), then the
  // rest right to left: link 1, then the base.
  const std::vector<std::string> expected = {
      "M.Tx", "M.Ty", "M.Tz", "M.Rx", "M.Ry", "M.Rz", "Tx2", "Ty2", "Tz2", "Rx2", "Ry2", "Rz2", "dq1", "dq2",
      "Rz1",  "Ry1",  "Rx1",  "Tz1",  "Ty1",  "Tx1",  "Rz0", "Ry0", "Rx0", "Tz0", "Ty0", "Tx0"};
  CHECK(names == expected);
}
