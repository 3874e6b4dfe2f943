// --loss and --loss-scale: the robust loss of identify's least squares.
#pragma once

#include <string>

#include "cli/command_builder.hpp"
#include "estimation/calibration.hpp"

namespace kinsynth::cli {

struct LossArguments {
  std::string loss = "squared";
  std::string scale;  // a length with its unit; empty: estimated from the data
};

// Binds --loss, --loss-scale.
void bind_loss_options(CommandBuilder& command, LossArguments& arguments);

// Sets the loss and its scale of `options`; CommandError for an unknown
// loss, a scale that is not a positive length, or a scale for plain least
// squares.
void apply_loss_options(const LossArguments& arguments, CalibrationOptions& options);

}  // namespace kinsynth::cli
