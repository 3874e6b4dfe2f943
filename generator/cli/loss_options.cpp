#include "cli/loss_options.hpp"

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

void bind_loss_options(CommandBuilder& command, LossArguments& arguments) {
  command.bind({{"--loss", &arguments.loss}, {"--loss-scale", &arguments.scale}});
}

void apply_loss_options(const LossArguments& arguments, CalibrationOptions& options) {
  options.solver.loss.kind = parse_loss(arguments.loss);
  if (arguments.scale.empty()) return;
  if (options.solver.loss.is_squared()) throw CommandError("--loss-scale: applies to a robust --loss only");
  options.loss_scale = parse_single_quantity(arguments.scale, Motion::Translation, "--loss-scale");
  if (!(*options.loss_scale > 0)) throw CommandError("--loss-scale: must be positive, e.g. 0.1mm");
}

}  // namespace kinsynth::cli
