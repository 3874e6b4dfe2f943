// kinsynth synthesize MODEL --measure ... --method rules|columns: a complete,
// irreducible calibration model for a measuring rig (paper section 4).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/quantity_list.hpp"
#include "cli/synthesis_report.hpp"

namespace kinsynth::cli {
namespace {

struct SynthesizeArguments {
  std::string model;
  std::string measure = "pose";
  std::string tool_point;
  std::string method = "rules";
  std::string strategy;
  int samples = 0;
  std::uint64_t seed = 1;
  bool json = false;
};

MeasurementSpec measurement_of(const SynthesizeArguments& a) {
  MeasurementSpec spec;
  const auto kind = parse_measurement_name(a.measure);
  if (!kind)
    throw CommandError("--measure: unknown measurement '" + a.measure +
                       "' (expected pose, position, relative-pose or relative-position)");
  spec.kind = *kind;
  if (!a.tool_point.empty()) spec.tool_point = parse_point(a.tool_point, "--tool-point");
  return spec;
}

SynthesisOptions options_of(const SynthesizeArguments& a) {
  SynthesisOptions o;
  if (a.method == "rules") {
    o.method = SynthesisMethod::Rules;
    if (!a.strategy.empty())
      throw CommandError("--strategy '" + a.strategy + "' applies to --method columns only");
  } else if (a.method == "columns") {
    o.method = SynthesisMethod::Columns;
    if (!a.strategy.empty()) o.strategy = a.strategy;
  } else {
    throw CommandError("--method: unknown method '" + a.method + "' (expected rules or columns)");
  }
  if (a.samples < 0) throw CommandError("--samples: expected a positive count, got " + std::to_string(a.samples));
  o.sampling.samples = a.samples;
  o.sampling.seed = a.seed;
  return o;
}

}  // namespace

void register_synthesize(CLI::App& app) {
  auto args = std::make_shared<SynthesizeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "synthesize",
      "A complete, irreducible calibration model for a measuring rig, by the paper's rules or by column "
      "selection; the output is a model file");
  cmd->add_option("MODEL", args->model, "model file (.kin) or built-in robot name")->required();
  cmd->add_option("--measure", args->measure, "pose, position, relative-pose or relative-position (default pose)");
  cmd->add_option("--tool-point", args->tool_point, "tool point x,y,z in the end frame (metres unless a unit is given)");
  cmd->add_option("--method", args->method, "rules (parallel/perpendicular axes) or columns (any axes; default rules)");
  cmd->add_option("--strategy", args->strategy,
                  "columns method: letters J B T L R applied in turn, optionally after Base (default L); see "
                  "docs/synthesis.md");
  cmd->add_option("--samples", args->samples, "number of random configurations m (default max(200, 10 x columns))");
  cmd->add_option("--seed", args->seed, "seed of the random configurations (default 1)");
  cmd->add_flag("--json", args->json, "print the result as JSON");
  cmd->callback([args] {
    const Model nominal = load_model_argument(args->model);
    const MeasurementSpec spec = measurement_of(*args);
    const SynthesisOptions options = options_of(*args);
    const SynthesisResult result = synthesize(nominal, spec, options);
    std::cout << (args->json ? synthesis_json_report(result, spec, options)
                             : synthesis_text_report(result, spec, options));
  });
}

}  // namespace kinsynth::cli
