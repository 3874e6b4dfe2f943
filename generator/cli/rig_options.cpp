#include "cli/rig_options.hpp"

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/option_values.hpp"
#include "cli/quantity_list.hpp"

namespace kinsynth::cli {

void add_rig_options(CLI::App& cmd, RigArguments& args, const std::string& measures) {
  cmd.add_option("--measure", args.measure, "what the rig measures: " + measures + " (default " + args.measure + ")");
  cmd.add_option("--tool-point", args.tool_point,
                 "the measured point x,y,z in the end frame, metres unless a unit is given (default: the model's)");
  cmd.add_option("--samples", args.samples,
                 "number m of random configurations, at most " + std::to_string(max_configurations) +
                     " (default max(200, 10 x columns))")
      ->check(CLI::Range(0, max_configurations));
  cmd.add_option("--seed", args.seed, "seed of the random configurations, a non-negative integer (default 1)")
      ->check(non_negative_integer());
}

MeasurementSpec measurement_spec(const RigArguments& args) {
  const auto kind = parse_measurement_name(args.measure);
  if (!kind)
    throw CommandError("--measure: unknown measurement '" + args.measure +
                       "' (expected pose, position, relative-pose or relative-position)");
  MeasurementSpec spec{*kind, std::nullopt};
  if (!args.tool_point.empty()) spec.tool_point = parse_point(args.tool_point, "--tool-point");
  return spec;
}

SamplingOptions sampling_options(const RigArguments& args) { return {args.samples, args.seed}; }

void add_synthesis_options(CLI::App& cmd, SynthesisArguments& args) {
  cmd.add_option("--method", args.method,
                 "rules (parallel/perpendicular axes; where they do not apply, columns takes over and the report says "
                 "why) or columns (any axes); default rules, or columns with --strategy");
  cmd.add_option("--strategy", args.strategy,
                 "columns method: letters J B T L R applied in turn, optionally after Base (default L); see "
                 "docs/synthesis.md");
}

SynthesisOptions synthesis_options(const SynthesisArguments& args, const RigArguments& rig) {
  SynthesisOptions o;
  const std::string method = !args.method.empty() ? args.method : args.strategy.empty() ? "rules" : "columns";
  if (method == "rules") {
    o.method = SynthesisMethod::Rules;
    if (!args.strategy.empty())
      throw CommandError("--strategy '" + args.strategy + "' applies to --method columns only");
  } else if (method == "columns") {
    o.method = SynthesisMethod::Columns;
    if (!args.strategy.empty()) o.strategy = args.strategy;
  } else {
    throw CommandError("--method: unknown method '" + method + "' (expected rules or columns)");
  }
  o.sampling = sampling_options(rig);
  return o;
}

}  // namespace kinsynth::cli
