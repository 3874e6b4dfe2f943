// The paper's column-selection strategies (section 4.2): the order in which
// the columns of the aggregated Jacobian are offered to the selection.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "analysis/aggregated_jacobian.hpp"
#include "model/model.hpp"

namespace kinsynth {

enum class StrategyStep {
  Joints,       // J: the joint-offset columns, first joint first
  Base,         // B: the columns of role Base (before the first joint), left to right
  Tool,         // T: the columns of role Tool (after the last joint), left to right
  LeftToRight,  // L: every column not yet ordered, left to right along the chain
  RightToLeft,  // R: every column not yet ordered, right to left
};

struct ColumnStrategy {
  std::string text;                // as the user wrote it, e.g. "BJL"
  std::vector<StrategyStep> steps; // as applied, with the implied J (see below)
  bool joints_implied = false;     // true when J was not written and is applied first
};

// Reads a strategy: an optional keyword "Base" (the measuring frame's six
// columns first; only meaningful for relative measurements, where it is also
// the default), then letters J B T L R applied in turn. A strategy without J
// behaves as if it began with J, because joint factors are kept whenever the
// strategy does not say otherwise (the paper's table keeps every joint in its
// L and R rows). Columns left over after the last letter are taken left to
// right. Throws SynthesisError naming the offending character.
ColumnStrategy parse_column_strategy(std::string_view text);

// Column indices of `jacobian` (built on `model`) in the order the strategy
// offers them. The measuring-frame columns of a relative measurement always
// come first: they are nuisance parameters the identification estimates in
// any case, so they absorb whatever they make unidentifiable.
std::vector<int> strategy_column_order(const Model& model, const AggregatedJacobian& jacobian,
                                       const ColumnStrategy& strategy);

}  // namespace kinsynth
