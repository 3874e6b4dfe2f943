#include "cli/loss_options.hpp"

#include <CLI/CLI.hpp>

#include "cli/command_error.hpp"
#include "cli/option_values.hpp"

namespace kinsynth::cli {
namespace {

runtime::LossKind parse_loss(const std::string& text) {
  for (runtime::LossKind k : {runtime::LossKind::Squared, runtime::LossKind::Huber, runtime::LossKind::Cauchy,
                              runtime::LossKind::SoftL1})
    if (text == runtime::loss_name(k)) return k;
  throw CommandError("--loss: '" + text + "' is not a loss; use squared, huber, cauchy or soft-l1");
}

}  // namespace

void add_loss_options(CLI::App& command, LossArguments& arguments) {
  command.add_option("--loss", arguments.loss,
                     "squared (plain least squares, the default), or a robust loss that discounts outlying "
                     "measurements: huber, cauchy or soft-l1 (docs/estimation.md)");
  command.add_option("--loss-scale", arguments.scale,
                     "the robust loss's scale, a residual length such as 0.1mm (default: estimated from the plain "
                     "least-squares residuals, stated in the report)");
}

void apply_loss_options(const LossArguments& arguments, CalibrationOptions& options) {
  options.solver.loss.kind = parse_loss(arguments.loss);
  if (arguments.scale.empty()) return;
  if (options.solver.loss.is_squared()) throw CommandError("--loss-scale: applies to a robust --loss only");
  options.loss_scale = parse_single_quantity(arguments.scale, Motion::Translation, "--loss-scale");
  if (!(*options.loss_scale > 0)) throw CommandError("--loss-scale: must be positive, e.g. 0.1mm");
}

}  // namespace kinsynth::cli
