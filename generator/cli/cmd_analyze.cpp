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
#include "cli/output_options.hpp"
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

MeasurementSpec measurement_from(const AnalyzeOptions& opt, const Model& model) {
  const MeasurementSpec spec = measurement_spec(opt.rig);
  // Without a tool point the origin of the end frame would be measured
  // silently; for a position-only rig that choice decides the result (it sets
  // s), so it has to be made explicitly.
  if (observed_quantity(spec.kind) == Measurement::Position && !spec.tool_point && !model.tool_point)
    throw CommandError("--measure " + opt.rig.measure + ": " + (model.name.empty() ? std::string("the model") : model.name) +
                       " has no tool point; give the measured point with --tool-point x,y,z");
  return spec;
}

}  // namespace

void register_analyze(CLI::App& app) {
  auto opt = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "analyze",
      "Identifiability analysis: how many geometric parameters a measuring rig identifies, which ones, and the "
      "relations binding the others (SVD of the aggregated Jacobian)");
  add_model_argument(*cmd, opt->model);
  add_rig_options(*cmd, opt->rig, "pose, position, relative-pose or relative-position");
  add_json_flag(*cmd, opt->json);
  cmd->add_flag("--as-written", opt->as_written,
                "analyse the model's own parameters instead of its complete model (for models written with "
                "explicit blocks, e.g. a reduced model)");
  add_report_option(*cmd, opt->report,
                    "singular values on a log scale with the rank threshold, the classification and relations");
  cmd->callback([opt] {
    const Model model = load_model_argument(opt->model);
    const MeasurementSpec spec = measurement_from(*opt, model);
    AnalysisOptions options;
    options.sampling = sampling_options(opt->rig);
    options.as_written = opt->as_written;
    const IdentifiabilityAnalysis analysis = analyze_identifiability(model, spec, options);
    std::cout << (opt->json ? analysis_report_json(analysis) : analysis_report_text(analysis));
    if (!opt->report.empty())
      write_report_directory(analysis_html_report(analysis, "kinsynth analyze " + opt->model.path + " --measure " +
                                                                 std::string(measurement_name(spec.kind))),
                             opt->report, opt->json ? std::cerr : std::cout);
  });
}

}  // namespace kinsynth::cli
