#include "synthesis/synthesize.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "analysis/complete_model.hpp"
#include "kinematics/resolution.hpp"
#include "synthesis/column_selection.hpp"
#include "synthesis/column_strategy.hpp"
#include "synthesis/synthesis_error.hpp"
#include "synthesis/synthesis_rules.hpp"

namespace kinsynth {
namespace {

std::string role_letter_list(const ColumnStrategy& s) {
  std::string out;
  for (StrategyStep step : s.steps) {
    switch (step) {
      case StrategyStep::Joints: out += 'J'; break;
      case StrategyStep::Base: out += 'B'; break;
      case StrategyStep::Tool: out += 'T'; break;
      case StrategyStep::LeftToRight: out += 'L'; break;
      case StrategyStep::RightToLeft: out += 'R'; break;
    }
  }
  return out;
}

// Greedy selection among the columns in `order`; every model column not kept
// becomes an elimination with `reason` and its residual as evidence.
struct SelectionEvidence {
  double smallest_kept = 0.0;
  double largest_rejected = 0.0;
};

std::vector<Elimination> eliminate_dependent(const AggregatedJacobian& a, const std::vector<int>& order,
                                             const std::string& reason, SelectionEvidence& evidence) {
  // The aggregated Jacobian's zero-column rule, as the analysis and the rank proof use it.
  const ColumnSelection sel = select_independent_columns(a.J, order, default_selection_tolerance, resolvable_fraction);
  evidence.smallest_kept = std::numeric_limits<double>::infinity();
  for (int c : order) {
    const double r = sel.residual[static_cast<std::size_t>(c)];
    if (sel.kept[static_cast<std::size_t>(c)])
      evidence.smallest_kept = std::min(evidence.smallest_kept, r);
    else
      evidence.largest_rejected = std::max(evidence.largest_rejected, r);
  }
  std::vector<Elimination> out;
  for (int c : order) {
    const int p = a.parameter_of_column[static_cast<std::size_t>(c)];
    if (p < 0 || sel.kept[static_cast<std::size_t>(c)]) continue;
    const double r = sel.residual[static_cast<std::size_t>(c)];
    out.push_back({static_cast<std::size_t>(p),
                   r == 0.0 ? "no effect on the measured quantity (zero column)"
                            : fmt::format("{} (residual {:.1e})", reason, r)});
  }
  return out;
}

std::vector<Elimination> by_columns(const Model& complete, const MeasurementSpec& measurement,
                                    const SynthesisOptions& options, std::string& applied,
                                    SelectionEvidence& evidence) {
  const ColumnStrategy strategy = parse_column_strategy(options.strategy);
  if (strategy.text.starts_with("Base") && !is_relative(measurement.kind))
    throw SynthesisError("strategy '" + strategy.text +
                         "': the keyword Base names the measuring frame of a relative measurement; "
                         "use --measure relative-pose or relative-position, or drop it");
  applied = (is_relative(measurement.kind) ? "Base " : "") + role_letter_list(strategy);
  const AggregatedJacobian a = aggregated_jacobian(complete, measurement, options.sampling);
  return eliminate_dependent(a, strategy_column_order(complete, a, strategy),
                             "dependent on the columns taken before it by strategy " + applied, evidence);
}

std::vector<Elimination> by_rules(const Model& complete, const MeasurementSpec& measurement,
                                  const SynthesisOptions& options, int& completed, SelectionEvidence& evidence) {
  RuleOutcome rules = rule_eliminations(complete, measurement.kind);
  // The rules' survivors go through the numeric selection, joints first then
  // left to right as the rules themselves prefer: whatever is still dependent
  // among them is a "middle" term the rules do not reach (paper 5.4). For
  // the cases the rules cover this finds nothing; it guards the others.
  std::vector<bool> dropped(complete.parameters.size(), false);
  for (const Elimination& e : rules.eliminations) dropped[e.parameter] = true;
  const AggregatedJacobian a = aggregated_jacobian(complete, measurement, options.sampling);
  std::vector<int> order;
  for (int pass = 0; pass < 3; ++pass) {
    for (std::size_t c = 0; c < a.parameter_of_column.size(); ++c) {
      const int p = a.parameter_of_column[c];
      const bool frame = p < 0;
      const bool offset = !frame && complete.parameters[static_cast<std::size_t>(p)].role == ParameterRole::JointOffset;
      if (!frame && dropped[static_cast<std::size_t>(p)]) continue;
      if ((pass == 0 && frame) || (pass == 1 && offset) || (pass == 2 && !frame && !offset))
        order.push_back(static_cast<int>(c));
    }
  }
  std::vector<Elimination> more =
      eliminate_dependent(a, order, "a middle term the rules do not reach, dependent on the rules' other terms (paper 5.4)",
                          evidence);
  completed = static_cast<int>(more.size());
  rules.eliminations.insert(rules.eliminations.end(), more.begin(), more.end());
  return rules.eliminations;
}

}  // namespace

std::string_view method_name(SynthesisMethod m) { return m == SynthesisMethod::Rules ? "rules" : "columns"; }

namespace {

void reduce(SynthesisResult& r, const MeasurementSpec& measurement, const SynthesisOptions& options,
            SynthesisMethod method) {
  r.method_used = method;
  SelectionEvidence evidence;
  const std::vector<Elimination> eliminations =
      method == SynthesisMethod::Rules ? by_rules(r.complete, measurement, options, r.numerically_completed, evidence)
                                       : by_columns(r.complete, measurement, options, r.strategy_applied, evidence);
  r.smallest_kept_residual = evidence.smallest_kept;
  r.largest_rejected_residual = evidence.largest_rejected;
  r.reduced = build_reduced_model(r.complete, eliminations);
  r.eliminated = describe_eliminations(r.complete, eliminations);
  r.proof = prove_reduction(r.complete, r.reduced, measurement, options.sampling);
  if (!r.proof.holds())
    throw SynthesisError(fmt::format(
        "{} method on {}: the reduced model has {} parameters but rank {}, the complete model rank {}; "
        "it is not complete and irreducible for this rig{}",
        method_name(method), r.complete.name, r.proof.parameters, r.proof.own_rank, r.proof.complete_rank,
        method == SynthesisMethod::Rules ? " (try --method columns)" : ""));
}

}  // namespace

SynthesisResult synthesize(const Model& nominal, const MeasurementSpec& rig, const SynthesisOptions& options) {
  Model with_tool = nominal;
  MeasurementSpec measurement = rig;
  if (measurement.tool_point) with_tool.tool_point = *measurement.tool_point;
  std::string tool_point_note;
  if (observed_quantity(measurement.kind) == Measurement::Position && with_tool.tool_point) {
    // The analysis's rule: a tool point closer to the last axis than the data resolve is on it.
    const ToolPointOnAxis snap = snap_to_last_axis(with_tool, *with_tool.tool_point);
    if (snap.moved > 0.0) {
      with_tool.tool_point = snap.point;
      measurement.tool_point = snap.point;
      tool_point_note = fmt::format(
          "the tool point is {:.3g} m from the axis of {}, closer than the data can resolve (below {:.3g} m): taken "
          "to be on the axis",
          snap.moved, snap.joint, snap.tolerance);
    }
  }
  SynthesisResult r;
  r.tool_point_note = tool_point_note;
  r.complete = complete_model(with_tool);
  if (options.method == SynthesisMethod::Columns) {
    reduce(r, measurement, options, SynthesisMethod::Columns);
    return r;
  }
  try {
    reduce(r, measurement, options, SynthesisMethod::Rules);
  } catch (const SynthesisError& e) {
    if (!options.fall_back_to_columns) throw;
    const Model complete = r.complete;
    r = SynthesisResult{};
    r.complete = complete;
    r.tool_point_note = tool_point_note;
    r.fallback_reason = e.what();
    reduce(r, measurement, options, SynthesisMethod::Columns);
  }
  return r;
}

}  // namespace kinsynth
