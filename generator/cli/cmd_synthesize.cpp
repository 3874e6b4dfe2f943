// kinsynth synthesize MODEL --measure ... --method rules|columns: a complete,
// irreducible calibration model for a measuring rig (paper section 4).
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/output_file.hpp"
#include "cli/rig_options.hpp"
#include "report/synthesis_report.hpp"

namespace kinsynth::cli {
namespace {

struct SynthesizeArguments {
  ModelArgument model;
  RigArguments rig;
  SynthesisArguments synthesis;
  std::string out;
  bool json = false, force = false;
};

void bind_options(CommandBuilder& cmd, SynthesizeArguments& o) {
  cmd.bind({{"--json", &o.json}, {"--out", &o.out}, {"--force", &o.force}});
  bind_model_argument(cmd, o.model);
  bind_rig_options(cmd, o.rig);
  bind_synthesis_options(cmd, o.synthesis);
}

void run(const SynthesizeArguments& o) {
  const Model nominal = load_model_argument(o.model);
  const MeasurementSpec spec = measurement_spec(o.rig, nominal);
  const SynthesisOptions options = synthesis_options(o.synthesis, o.rig);
  const SynthesisResult result = synthesize(nominal, spec, options);
  write_output_or_print(o.out,
                        o.json ? synthesis_json_report(result, spec, options)
                               : synthesis_text_report(result, spec, options),
                        o.force, o.json ? "the synthesis as JSON" : "the reduced model");
}

}  // namespace

void register_synthesize(CLI::App& app) { add_command(app, "synthesize", bind_options, run); }

}  // namespace kinsynth::cli
