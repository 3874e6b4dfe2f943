#include "synthesis/column_strategy.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "synthesis/synthesis_error.hpp"

namespace kinsynth {
namespace {

constexpr std::string_view kMeasuringFrameKeyword = "Base";

StrategyStep step_of_letter(char c, std::string_view text, std::size_t at) {
  switch (c) {
    case 'J': return StrategyStep::Joints;
    case 'B': return StrategyStep::Base;
    case 'T': return StrategyStep::Tool;
    case 'L': return StrategyStep::LeftToRight;
    case 'R': return StrategyStep::RightToLeft;
    default:
      throw SynthesisError(fmt::format(
          "strategy '{}': unknown letter '{}' at position {} (expected J, B, T, L or R, "
          "optionally after the keyword Base)",
          text, c, at + 1));
  }
}

bool step_takes(StrategyStep step, const Parameter& p) {
  switch (step) {
    case StrategyStep::Joints: return p.role == ParameterRole::JointOffset;
    case StrategyStep::Base: return p.role == ParameterRole::Base;
    case StrategyStep::Tool: return p.role == ParameterRole::Tool;
    case StrategyStep::LeftToRight:
    case StrategyStep::RightToLeft: return true;
  }
  return false;
}

}  // namespace

ColumnStrategy parse_column_strategy(std::string_view text) {
  ColumnStrategy s;
  s.text = std::string(text);
  std::size_t at = 0;
  if (text.starts_with(kMeasuringFrameKeyword)) at = kMeasuringFrameKeyword.size();
  // Separators between the keyword and the letters are allowed: "Base BJL", "Base+BJL".
  while (at < text.size() && (text[at] == ' ' || text[at] == '+' || text[at] == ',')) ++at;
  bool has_joints = false;
  for (; at < text.size(); ++at) {
    const StrategyStep step = step_of_letter(text[at], text, at);
    if (std::find(s.steps.begin(), s.steps.end(), step) != s.steps.end())
      throw SynthesisError(fmt::format("strategy '{}': letter '{}' given twice", text, text[at]));
    has_joints = has_joints || step == StrategyStep::Joints;
    s.steps.push_back(step);
  }
  if (!has_joints) {
    s.steps.insert(s.steps.begin(), StrategyStep::Joints);
    s.joints_implied = true;
  }
  return s;
}

std::vector<int> strategy_column_order(const Model& model, const AggregatedJacobian& jacobian,
                                       const ColumnStrategy& strategy) {
  const int columns = static_cast<int>(jacobian.parameter_of_column.size());
  std::vector<int> order;
  std::vector<bool> placed(static_cast<std::size_t>(columns), false);
  auto place = [&](int c) {
    if (placed[static_cast<std::size_t>(c)]) return;
    placed[static_cast<std::size_t>(c)] = true;
    order.push_back(c);
  };
  for (int c = 0; c < columns; ++c)
    if (jacobian.parameter_of_column[static_cast<std::size_t>(c)] < 0) place(c);

  // Model columns are in Model::parameters order, which is the chain order.
  auto offer = [&](StrategyStep step, bool reverse) {
    for (int k = 0; k < columns; ++k) {
      const int c = reverse ? columns - 1 - k : k;
      const int p = jacobian.parameter_of_column[static_cast<std::size_t>(c)];
      if (p >= 0 && step_takes(step, model.parameters[static_cast<std::size_t>(p)])) place(c);
    }
  };
  for (StrategyStep step : strategy.steps) offer(step, step == StrategyStep::RightToLeft);
  offer(StrategyStep::LeftToRight, false);
  return order;
}

}  // namespace kinsynth
