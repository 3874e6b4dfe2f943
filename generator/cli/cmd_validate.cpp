// kinsynth validate MODEL --data FILE: how well a model predicts
// measurements (typically ones it was not fitted to).
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/data_options.hpp"
#include "cli/commands.hpp"
#include "cli/measurement_kind.hpp"
#include "cli/model_argument.hpp"
#include "cli/placement_text.hpp"
#include "cli/validation_html.hpp"
#include "cli/validation_report.hpp"
#include "error/error.hpp"
#include "io/measurement_file.hpp"
#include "report/validation_json.hpp"

namespace kinsynth::cli {
namespace {

struct ValidateOptions {
  ModelArgument model;
  DataFormatArguments format;
  std::string data, measure, nominal, report;
  bool per_pose = false, json = false;
};

ModelValidation validated(const Model& model, MeasurementKind kind, const Observations& obs) {
  try {
    return validate_model(model, kind, obs);
  } catch (const InputError& e) {
    throw CommandError(std::string("validate: ") + e.what());
  }
}

void run(const ValidateOptions& o) {
  const Model model = load_model_argument(o.model);
  const MeasurementTable table = load_measurements(model, o.data, measurement_format(o.format));
  const MeasurementKind kind = measurement_kind(o.measure, table.kind, o.data);
  std::vector<NamedValidation> models;
  if (!o.nominal.empty()) {
    const Model nominal = load_model_argument(o.nominal);
    if (nominal.joints.size() != model.joints.size())
      throw CommandError("--nominal: the model has " + std::to_string(nominal.dof()) + " joints, " + o.model.path + " has " +
                         std::to_string(model.dof()));
    models.push_back({"nominal", validated(nominal, kind, table.observations)});
  }
  models.push_back({o.nominal.empty() ? "model" : "calibrated", validated(model, kind, table.observations)});
  if (o.json) {
    std::vector<std::pair<std::string, ModelValidation>> named;
    for (const NamedValidation& m : models) named.emplace_back(m.name, m.validation);
    std::cout << validation_json(o.data, named) << "\n";
  } else {
    std::cout << validation_report(models, o.per_pose);
  }
  if (!o.json && models.back().validation.placement)
    std::cout << "measuring-frame placement fitted to these data: " << format_placement(*models.back().validation.placement)
              << "\n";
  if (!o.report.empty()) write_validation_report(o.report, "kinsynth validate " + o.model.path + " --data " + o.data, models);
}

void bind_options(CommandBuilder& cmd, ValidateOptions& o) {
  cmd.bind({{"--nominal", &o.nominal}, {"--per-pose", &o.per_pose}, {"--json", &o.json}, {"--report", &o.report}});
  bind_measurement_file_options(cmd, o.data, o.measure);
  bind_model_argument(cmd, o.model);
  bind_data_format_options(cmd, o.format);
}

}  // namespace

void register_validate(CLI::App& app) { add_command(app, "validate", bind_options, run); }

}  // namespace kinsynth::cli
