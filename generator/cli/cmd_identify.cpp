// kinsynth identify MODEL --data FILE: least-squares estimation of the
// model's non-fixed parameters from measurements (paper 5.3, 6.2), for
// rigs that measure in the robot's base frame or, with --measure
// relative-position|relative-pose, in a measuring frame at an unknown place.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/data_options.hpp"
#include "cli/commands.hpp"
#include "cli/loss_options.hpp"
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
#include "io/residuals_csv.hpp"
#include "cli/option_values.hpp"
#include "estimation/pose_residuals.hpp"
#include "report/calibration_json.hpp"
#include "report/calibration_text.hpp"

namespace kinsynth::cli {
namespace {

struct IdentifyOptions {
  ModelArgument model;
  DataFormatArguments format;
  SigmaArguments sigma;
  std::string data, measure, out, placement_out, validate, report, residuals_out;
  LossArguments loss;
  double holdout = 0, outlier_k = 3;
  int max_iterations = 100;
  bool force = false, json = false;
};

// `width`: that of the longest name, so that URDF joint offsets
// (dshoulder_pan_joint) keep the columns aligned.
std::string parameter_line(const ParameterEstimate& p, std::size_t width) {
  const bool length = p.motion == Motion::Translation;
  const double scale = length ? 1e3 : 180.0 / std::numbers::pi;
  const char* unit = length ? "mm" : "deg";
  return fmt::format("{:<{}} {:>13.5f} {:<3}{:>13.5f} {:<3}{:>11.5f} {:<3}{:>11.5g} {}\n", p.name, width, p.nominal * scale, unit,
                     p.estimate * scale, unit, (p.estimate - p.nominal) * scale, unit, p.sigma * scale, unit);
}

// The calibrated model file: the model, then the evidence as comments.
std::string calibrated_model_text(const CalibrationResult& r, const IdentifyOptions& o) {
  const EstimationSummary& s = r.estimation;
  std::string text = print_model(r.calibrated);
  text += fmt::format("# calibrated by kinsynth identify from {} ({} {} measurements)\n# RMS residual {:.6g} "
                      "(per coordinate, SI units), {}\n# standard deviations:\n",
                      o.data, s.solver.measurements, measurement_name(r.kind), s.rms_after, s.message);
  if (!s.loss.is_squared())
    text += fmt::format("# loss {} with scale {:.6g} (SI units)\n", runtime::loss_name(s.loss.kind), s.loss.scale);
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

ValidationRecord validation_of(const Model& nominal, const CalibrationResult& r, const Observations& data,
                               const std::string& what) {
  try {
    return {what, validate_model(nominal, r.kind, data), validate_model(r.calibrated, r.kind, data)};
  } catch (const InputError& e) {
    throw CommandError(what + ": " + e.what());
  }
}

std::string validation_text(const ValidationRecord& v) {
  return v.data + ": " + validation_report({{"nominal", v.nominal}, {"calibrated", v.calibrated}}, false);
}

void run(const IdentifyOptions& o) {
  if (o.max_iterations < 0) throw CommandError("--max-iterations: must not be negative");
  const Model model = load_model_argument(o.model);
  const MeasurementFormat format = measurement_format(o.format);
  MeasurementTable table = load_measurements(model, o.data, format);
  const MeasurementKind kind = measurement_kind(o.measure, table.kind, o.data);
  apply_sigmas(o.sigma, observed_quantity(kind), table.observations);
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
  if (!(o.outlier_k > 0)) throw CommandError("--outlier-k: must be positive, e.g. 3");
  require_distinct_outputs({{"--out", o.out}, {"--placement-out", o.placement_out}, {"--residuals-out", o.residuals_out}});
  CalibrationOptions options;
  options.solver.max_iterations = o.max_iterations;
  apply_loss_options(o.loss, options);
  CalibrationResult r;
  try {
    r = calibrate(model, kind, fit_data, options);
  } catch (const InputError& e) {
    throw CommandError(std::string(e.what()) + "; reduce the model first (kinsynth synthesize --measure " +
                       std::string(measurement_name(kind)) + ") or measure more varied configurations");
  }
  const EstimationSummary& s = r.estimation;
  const Measurement observed = observed_quantity(kind);
  const ResidualReport residuals =
      residual_report(r.fitted, observed, fit_data, r.fitted.nominal_parameters(), s, o.outlier_k);
  std::vector<ValidationRecord> validations;
  if (s.converged && o.holdout > 0)
    validations.push_back(validation_of(model, r, held_data, fmt::format("held out ({} poses)", held_data.configurations.cols())));
  if (s.converged && !o.validate.empty())
    validations.push_back(validation_of(model, r, load_measurements(model, o.validate, format).observations, "--validate " + o.validate));
  // With --json stdout carries the JSON alone; notes go to stderr.
  std::ostream& note = o.json ? std::cerr : std::cout;
  if (o.json) {
    std::cout << calibration_json(r, o.data, residuals, validations);
  } else {
    std::cout << fmt::format("{} {} measurements, {} estimated parameters{}\n{}\n", s.solver.measurements,
                             measurement_name(kind), s.estimated.size(),
                             r.placement ? " (6 of them the measuring frame's placement)" : "", s.message);
    std::cout << loss_text(r);
    if (r.placement_start)
      std::cout << fmt::format("measuring frame: closed-form start {} (registration RMS {:.4g} mm)\n",
                               format_placement(*r.placement_start), r.registration_rms * 1e3);
    std::cout << fmt::format("RMS residual: {:.4g} before, {:.4g} after (per measured coordinate; metres, and radians "
                             "for rotation)\n",
                             s.rms_before, s.rms_after);
    std::size_t width = 8;
    for (const ParameterEstimate& p : r.parameters) width = std::max(width, p.name.size());
    const std::string header =
        fmt::format("{:<{}} {:>16} {:>16} {:>14} {:>14}\n", "param", width, "nominal", "estimate", "change", "std dev");
    std::cout << "robot:\n" << header;
    for (const ParameterEstimate& p : r.parameters)
      if (!p.placement) std::cout << parameter_line(p, width);
    if (r.placement) {
      std::cout << "measuring-frame placement (the robot base in the measuring frame):\n" << header;
      for (const ParameterEstimate& p : r.parameters)
        if (p.placement) std::cout << parameter_line(p, width);
      std::cout << "placement: " << format_placement(*r.placement) << "\n";
    }
    std::cout << diagnostics_text(r) << residuals_text(residuals, observed);
    for (const std::string& w : r.warnings) std::cout << "warning: " << w << "\n";
    for (const ValidationRecord& v : validations) {
      std::cout << validation_text(v);
      const std::string bad = likely_bad_text(v.calibrated, outlier_sigma(residuals), o.outlier_k);
      if (!bad.empty()) std::cout << "  " << bad << "\n";
    }
  }
  if (!o.report.empty() && s.covariance.size() > 0)
    write_identify_report(o.report, "kinsynth identify " + o.model.path + " --data " + o.data, r, fit_data,
                          residuals, validations, loss_text(r), note);
  if (!s.converged) {
    std::string hint;
    if (!is_relative(kind) && s.solver.fault() == runtime::Fault::StartingModel)
      hint = "; if the measuring system stands at an unknown place, use --measure relative-" +
             std::string(measurement_name(kind));
    throw CommandError("the estimation did not converge: " + s.message + hint + "; nothing written");
  }
  if (!o.out.empty()) {
    write_output_file(o.out, calibrated_model_text(r, o), o.force);
    note << "wrote the calibrated robot model to " << o.out << "\n";
  }
  if (!o.placement_out.empty()) {
    write_output_file(o.placement_out, format_placement(*r.placement) + "\n", o.force);
    note << "wrote the measuring-frame placement to " << o.placement_out << "\n";
  }
  if (!o.residuals_out.empty()) {
    write_output_file(o.residuals_out, format_residuals_csv(model, observed, fit_data, residuals), o.force);
    note << "wrote the residual of every measurement to " << o.residuals_out << "\n";
  }
}

void bind_options(CommandBuilder& cmd, IdentifyOptions& o) {
  bind_model_argument(cmd, o.model);
  bind_measurement_file_options(cmd, o.data, o.measure);
  bind_data_format_options(cmd, o.format);
  bind_sigma_options(cmd, o.sigma);
  bind_loss_options(cmd, o.loss);
  cmd.bind({{"--out", &o.out}, {"--placement-out", &o.placement_out}, {"--validate", &o.validate},
             {"--holdout", &o.holdout}, {"--max-iterations", &o.max_iterations}, {"--residuals-out", &o.residuals_out},
             {"--outlier-k", &o.outlier_k}, {"--json", &o.json}, {"--force", &o.force}, {"--report", &o.report}});
}

}  // namespace

void register_identify(CLI::App& app) { add_command(app, "identify", bind_options, run); }

}  // namespace kinsynth::cli
