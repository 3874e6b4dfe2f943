// kinsynth identify MODEL --data FILE: least-squares estimation of the
// model's non-fixed parameters from measurements (paper 5.3, 6.2).
#include <cmath>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/command_error.hpp"
#include "cli/commands.hpp"
#include "cli/model_argument.hpp"
#include "cli/identify_report.hpp"
#include "cli/output_file.hpp"
#include "report/describe.hpp"
#include "estimation/estimate_uncertainty.hpp"
#include "estimation/least_squares.hpp"
#include "io/measurement_file.hpp"
#include "io/printer.hpp"

namespace kinsynth::cli {
namespace {

struct IdentifyOptions {
  ModelArgument model;
  std::string data, out, report;
  int max_iterations = 30;
  bool force = false;
};

void run(const IdentifyOptions& o) {
  const Model model = load_model_argument(o.model);
  const MeasurementTable table = load_measurements(model, o.data);
  const Observations& obs = table.observations;
  const std::size_t estimated = model.free_parameters().size();
  const auto rows = static_cast<double>(obs.measured.size());
  if (rows <= static_cast<double>(estimated))
    throw CommandError(fmt::format("{} measured values cannot determine {} parameters", obs.measured.size(), estimated));
  EstimationSummary s;
  Eigen::MatrixXd cov;  // eq. (28), with the noise level the residual implies
  try {
    s = estimate_parameters(model, table.kind, obs, o.max_iterations);
    cov = estimate_uncertainty(model, table.kind, obs, s).covariance;
  } catch (const std::invalid_argument& e) {
    throw CommandError(std::string(e.what()) + "; reduce the model first (kinsynth synthesize) or measure more varied configurations");
  }
  const Model calibrated = calibrated_model(model, s);

  std::cout << fmt::format("{} {} measurements, {} estimated parameters\n{}\n", obs.configurations.cols(),
                           table.kind == Measurement::Pose ? "pose" : "position", estimated, s.message);
  std::cout << fmt::format("RMS residual: {:.4g} before, {:.4g} after (per measured coordinate; metres, and radians for rotation)\n",
                           std::sqrt(2 * s.initial_cost / rows), std::sqrt(2 * s.final_cost / rows));
  std::cout << fmt::format("{:<8} {:>14} {:>14} {:>12} {:>12}\n", "param", "nominal", "estimate", "change", "std dev");
  for (std::size_t c = 0; c < s.estimated.size(); ++c) {
    const Parameter& p = model.parameters[s.estimated[c]];
    const bool length = p.motion.motion == Motion::Translation;
    const double scale = length ? 1e3 : 180.0 / 3.14159265358979323846;
    const char* unit = length ? "mm" : "deg";
    const double est = s.parameters[static_cast<Eigen::Index>(s.estimated[c])];
    std::cout << fmt::format("{:<8} {:>11.5f} {:<3}{:>11.5f} {:<3}{:>9.5f} {:<3}{:>9.5f} {}\n", p.name, p.nominal * scale, unit,
                             est * scale, unit, (est - p.nominal) * scale, unit,
                             std::sqrt(cov(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(c))) * scale, unit);
  }
  if (!o.report.empty())
    write_identify_report(o.report, "kinsynth identify " + o.model.path + " --data " + o.data, model, table.kind, obs, s, cov);
  if (!s.converged) throw CommandError("the estimation did not converge: " + s.message);
  if (!o.out.empty()) {
    write_output_file(o.out, print_model(calibrated), o.force);
    std::cout << "wrote the calibrated model to " << o.out << "\n";
  }
}

}  // namespace

void register_identify(CLI::App& app) {
  auto opt = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = app.add_subcommand("identify", "Estimate the model's non-fixed parameters from measurements (least squares)");
  add_model_argument(*cmd, opt->model, "model file (.kin, .urdf or .yaml) or built-in robot name; best a reduced model");
  cmd->add_option("--data", opt->data, "measurement file (docs/estimation.md)")->required();
  cmd->add_option("--out", opt->out, "write the calibrated model to this file");
  cmd->add_option("--max-iterations", opt->max_iterations, "Gauss-Newton iteration limit, 1 to 10000 (default 30)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--report", opt->report,
                  "write an HTML report with plots (estimates with error bars, residuals per pose before and after) "
                  "and its JSON into this directory");
  cmd->add_flag("--force", opt->force, "replace an existing output file");
  cmd->callback([opt] { run(*opt); });
}

}  // namespace kinsynth::cli
