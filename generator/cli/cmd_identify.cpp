// kinsynth identify MODEL --data FILE: least-squares estimation of the
// model's non-fixed parameters from measurements (paper 5.3, 6.2), for
// rigs that measure in the robot's base frame or, with --measure
// relative-position|relative-pose, in a measuring frame at an unknown place.
#include <iostream>
#include <memory>
#include <cmath>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/measurement_kind.hpp"
#include "cli/model_argument.hpp"
#include "cli/identify_report.hpp"
#include "cli/output_file.hpp"
#include "cli/placement_text.hpp"
#include "cli/validation_report.hpp"
#include "error/error.hpp"
#include "estimation/calibration.hpp"
#include "io/measurement_file.hpp"
#include "estimation/validation.hpp"
#include "io/printer.hpp"

namespace kinsynth::cli {
namespace {

struct IdentifyOptions {
  ModelArgument model;
  std::string data, measure, out, placement_out, validate, report;
  double holdout = 0;
  int max_iterations = 100;
  bool force = false;
};

std::string parameter_line(const ParameterEstimate& p) {
  const bool length = p.motion == Motion::Translation;
  const double scale = length ? 1e3 : 180.0 / std::numbers::pi;
  const char* unit = length ? "mm" : "deg";
  return fmt::format("{:<8} {:>13.5f} {:<3}{:>13.5f} {:<3}{:>11.5f} {:<3}{:>11.5g} {}\n", p.name, p.nominal * scale, unit,
                     p.estimate * scale, unit, (p.estimate - p.nominal) * scale, unit, p.sigma * scale, unit);
}

// The calibrated model file: the model, then the evidence as comments.
std::string calibrated_model_text(const CalibrationResult& r, const IdentifyOptions& o) {
  const EstimationSummary& s = r.estimation;
  std::string text = print_model(r.calibrated);
  text += fmt::format("# calibrated by kinsynth identify from {} ({} {} measurements)\n# RMS residual {:.6g} "
                      "(per coordinate, SI units), {}\n# standard deviations:\n",
                      o.data, s.solver.measurements, measurement_name(r.kind), s.rms_after, s.message);
  for (const ParameterEstimate& p : r.parameters)
    if (!p.placement)
      text += fmt::format("#   {} {}\n", p.name,
                          p.motion == Motion::Translation ? fmt::format("{:.6g} mm", p.sigma * 1e3)
                                                          : fmt::format("{:.6g} deg", p.sigma * 180 / std::numbers::pi));
  if (r.placement) text += "# measuring-frame placement: " + format_placement(*r.placement) + "\n";
  return text;
}

// Poses i with floor((i + 1) f) > floor(i f): a fraction f spread evenly
// over the file, the same on every run.
void split_holdout(long poses, double fraction, std::vector<Eigen::Index>& fit, std::vector<Eigen::Index>& held) {
  for (long i = 0; i < poses; ++i) {
    const bool out = std::floor(static_cast<double>(i + 1) * fraction) > std::floor(static_cast<double>(i) * fraction);
    (out ? held : fit).push_back(static_cast<Eigen::Index>(i));
  }
}

void report_validation(const Model& nominal, const CalibrationResult& r, const Observations& data,
                       const std::string& what) {
  std::vector<NamedValidation> models;
  try {
    models.push_back({"nominal", validate_model(nominal, r.kind, data)});
    models.push_back({"calibrated", validate_model(r.calibrated, r.kind, data)});
  } catch (const InputError& e) {
    throw CommandError(what + ": " + e.what());
  }
  std::cout << what << ": " << validation_report(models, false);
}

void run(const IdentifyOptions& o) {
  if (o.max_iterations < 0) throw CommandError("--max-iterations: must not be negative");
  const Model model = load_model_argument(o.model);
  const MeasurementTable table = load_measurements(model, o.data);
  const MeasurementKind kind = measurement_kind(o.measure, table.kind, o.data);
  if (!(o.holdout >= 0 && o.holdout < 1)) throw CommandError("--holdout: a fraction in [0, 1), e.g. 0.2");
  if (o.holdout > 0 && !o.validate.empty()) throw CommandError("--holdout and --validate: choose one");
  Observations fit_data = table.observations, held_data;
  if (o.holdout > 0) {
    std::vector<Eigen::Index> fit, held;
    split_holdout(static_cast<long>(table.observations.configurations.cols()), o.holdout, fit, held);
    if (held.empty()) throw CommandError("--holdout: the fraction holds out no pose; give a larger one");
    fit_data = select_observations(table.observations, fit);
    held_data = select_observations(table.observations, held);
  }
  if (!o.placement_out.empty() && !is_relative(kind))
    throw CommandError("--placement-out: only a relative rig (--measure relative-position|relative-pose) has a placement");
  CalibrationOptions options;
  options.solver.max_iterations = o.max_iterations;
  CalibrationResult r;
  try {
    r = calibrate(model, kind, fit_data, options);
  } catch (const InputError& e) {
    throw CommandError(std::string(e.what()) + "; reduce the model first (kinsynth synthesize --measure " +
                       std::string(measurement_name(kind)) + ") or measure more varied configurations");
  }
  const EstimationSummary& s = r.estimation;
  std::cout << fmt::format("{} {} measurements, {} estimated parameters{}\n{}\n", s.solver.measurements,
                           measurement_name(kind), s.estimated.size(),
                           r.placement ? " (6 of them the measuring frame's placement)" : "", s.message);
  if (r.placement_start)
    std::cout << fmt::format("measuring frame: closed-form start {} (registration RMS {:.4g} mm)\n",
                             format_placement(*r.placement_start), r.registration_rms * 1e3);
  std::cout << fmt::format("RMS residual: {:.4g} before, {:.4g} after (per measured coordinate; metres, and radians "
                           "for rotation)\n",
                           s.rms_before, s.rms_after);
  const std::string header = fmt::format("{:<8} {:>16} {:>16} {:>14} {:>14}\n", "param", "nominal", "estimate", "change", "std dev");
  std::cout << "robot:\n" << header;
  for (const ParameterEstimate& p : r.parameters)
    if (!p.placement) std::cout << parameter_line(p);
  if (r.placement) {
    std::cout << "measuring-frame placement (the robot base in the measuring frame):\n" << header;
    for (const ParameterEstimate& p : r.parameters)
      if (p.placement) std::cout << parameter_line(p);
    std::cout << "placement: " << format_placement(*r.placement) << "\n";
  }
  for (const std::string& w : r.warnings) std::cout << "warning: " << w << "\n";
  if (!o.report.empty() && s.covariance.size() > 0)
    write_identify_report(o.report, "kinsynth identify " + o.model.path + " --data " + o.data, r.fitted,
                          observed_quantity(kind), fit_data, s, s.covariance);
  if (!s.converged) {
    std::string hint;
    if (!is_relative(kind) && s.solver.fault() == runtime::Fault::StartingModel)
      hint = "; if the measuring system stands at an unknown place, use --measure relative-" +
             std::string(measurement_name(kind));
    throw CommandError("the estimation did not converge: " + s.message + hint + "; nothing written");
  }
  if (o.holdout > 0) report_validation(model, r, held_data, fmt::format("held out ({} poses)", held_data.configurations.cols()));
  if (!o.validate.empty())
    report_validation(model, r, load_measurements(model, o.validate).observations, "--validate " + o.validate);
  if (!o.out.empty()) {
    write_output_file(o.out, calibrated_model_text(r, o), o.force);
    std::cout << "wrote the calibrated robot model to " << o.out << "\n";
  }
  if (!o.placement_out.empty()) {
    write_output_file(o.placement_out, format_placement(*r.placement) + "\n", o.force);
    std::cout << "wrote the measuring-frame placement to " << o.placement_out << "\n";
  }
}

}  // namespace

void register_identify(CLI::App& app) {
  auto opt = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = app.add_subcommand("identify", "Estimate the model's non-fixed parameters from measurements (least squares)");
  add_model_argument(*cmd, opt->model, "model file (.kin, .urdf or .yaml) or built-in robot name; best a reduced model");
  cmd->add_option("--data", opt->data, "measurement file (docs/estimation.md)")->required();
  cmd->add_option("--measure", opt->measure,
                  "position, pose (default: what the file holds), or relative-position / relative-pose for a "
                  "measuring system at an unknown place (its placement is estimated too)");
  cmd->add_option("--out", opt->out, "write the calibrated robot model (without the placement) to this file");
  cmd->add_option("--placement-out", opt->placement_out,
                  "relative rigs: write the estimated placement (x,y,z,rx,ry,rz) to this file");
  cmd->add_option("--validate", opt->validate,
                  "also report the nominal and the calibrated model's errors on this measurement file");
  cmd->add_option("--holdout", opt->holdout,
                  "fit to all but this fraction of the poses (spread evenly over the file) and report the errors on "
                  "the held-out ones");
  cmd->add_option("--max-iterations", opt->max_iterations, "Levenberg-Marquardt iteration limit, 1 to 10000 (default 100)")
      ->check(CLI::Range(1, 10000));
  cmd->add_flag("--force", opt->force, "replace existing output files");
  cmd->add_option("--report", opt->report,
                  "write an HTML report with plots (estimates with error bars, residuals per pose before and after) "
                  "and its JSON into this directory");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace kinsynth::cli
