#include "cli/rig_options.hpp"

#include "cli/command_error.hpp"
#include "cli/quantity_list.hpp"

namespace kinsynth::cli {

void bind_rig_options(CommandBuilder& command, RigArguments& args) {
  command.bind({{"--measure", &args.measure}, {"--tool-point", &args.tool_point}, {"--samples", &args.samples},
                {"--seed", &args.seed}});
}

MeasurementSpec measurement_spec(const RigArguments& args, const Model& model) {
  const auto kind = parse_measurement_name(args.measure);
  if (!kind)
    throw CommandError("--measure: unknown measurement '" + args.measure +
                       "' (expected pose, position, relative-pose or relative-position)");
  MeasurementSpec spec{*kind, std::nullopt};
  if (!args.tool_point.empty()) spec.tool_point = parse_point(args.tool_point, "--tool-point");
  if (observed_quantity(spec.kind) == Measurement::Position && !spec.tool_point && !model.tool_point)
    throw CommandError("--measure " + args.measure + ": " + (model.name.empty() ? std::string("the model") : model.name) +
                       " has no tool point; give the measured point with --tool-point x,y,z");
  return spec;
}

SamplingOptions sampling_options(const RigArguments& args) { return {args.samples, args.seed}; }

void bind_synthesis_options(CommandBuilder& command, SynthesisArguments& args) {
  command.bind({{"--method", &args.method}, {"--strategy", &args.strategy}});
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
