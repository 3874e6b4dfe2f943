// kinsynth synthesize MODEL --measure ... --method rules|columns: a complete,
// irreducible calibration model for a measuring rig (paper section 4).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/output_options.hpp"
#include "cli/model_argument.hpp"
#include "cli/rig_options.hpp"
#include "report/synthesis_report.hpp"

namespace kinsynth::cli {
namespace {

struct SynthesizeArguments {
  ModelArgument model;
  RigArguments rig;
  SynthesisArguments synthesis;
  bool json = false;
};

}  // namespace

void register_synthesize(CLI::App& app) {
  auto args = std::make_shared<SynthesizeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "synthesize",
      "A complete, irreducible calibration model for a measuring rig, by the paper's rules or by column "
      "selection; the output is a model file");
  add_model_argument(*cmd, args->model);
  add_rig_options(*cmd, args->rig, "pose, position, relative-pose or relative-position");
  add_synthesis_options(*cmd, args->synthesis);
  add_json_flag(*cmd, args->json);
  cmd->callback([args] {
    const Model nominal = load_model_argument(args->model);
    const MeasurementSpec spec = measurement_spec(args->rig);
    const SynthesisOptions options = synthesis_options(args->synthesis, args->rig);
    const SynthesisResult result = synthesize(nominal, spec, options);
    std::cout << (args->json ? synthesis_json_report(result, spec, options)
                             : synthesis_text_report(result, spec, options));
  });
}

}  // namespace kinsynth::cli
