// kinsynth analyze MODEL --measure ...: which geometric parameters a
// measuring rig can identify, with the evidence (paper sections 3, 5.4, 5.5).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "analysis/identifiability.hpp"
#include "report/analysis_html.hpp"
#include "report/analysis_json.hpp"
#include "report/analysis_text.hpp"
#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/output_file.hpp"
#include "cli/rig_options.hpp"

namespace kinsynth::cli {
namespace {

struct AnalyzeOptions {
  ModelArgument model;
  RigArguments rig;
  bool json = false;
  bool as_written = false;
  std::string report;
};

void bind_options(CommandBuilder& cmd, AnalyzeOptions& o) {
  cmd.bind({{"--json", &o.json}, {"--as-written", &o.as_written}, {"--report", &o.report}});
  bind_model_argument(cmd, o.model);
  bind_rig_options(cmd, o.rig);
}

void run(const AnalyzeOptions& o) {
  const Model model = load_model_argument(o.model);
  const MeasurementSpec spec = measurement_spec(o.rig, model);
  AnalysisOptions options;
  options.sampling = sampling_options(o.rig);
  options.as_written = o.as_written;
  const IdentifiabilityAnalysis analysis = analyze_identifiability(model, spec, options);
  std::cout << (o.json ? analysis_report_json(analysis) : analysis_report_text(analysis));
  if (!o.report.empty())
    write_report_directory(analysis_html_report(analysis, "kinsynth analyze " + o.model.path + " --measure " +
                                                               std::string(measurement_name(spec.kind))),
                           o.report, o.json ? std::cerr : std::cout);
}

}  // namespace

void register_analyze(CLI::App& app) { add_command(app, "analyze", bind_options, run); }

}  // namespace kinsynth::cli
