// How commands that read measurement files learn the files' layout
// (--units, --columns) and, for identification, the measurements'
// uncertainties (--position-sigma, --orientation-sigma).
#pragma once

#include <string>

#include "cli/command_builder.hpp"
#include "io/measurement_file.hpp"

namespace kinsynth::cli {

struct DataFormatArguments {
  std::string units, columns;
  bool inverse_poses = false;
};

// Binds --units, --columns, --inverse-poses.
void bind_data_format_options(CommandBuilder& command, DataFormatArguments& args);
// Throws CommandError naming the option and the place in its value.
MeasurementFormat measurement_format(const DataFormatArguments& args);

struct SigmaArguments {
  std::string position, orientation;
};

// Binds --position-sigma, --orientation-sigma.
void bind_sigma_options(CommandBuilder& command, SigmaArguments& args);

// Sets obs.coordinate_scale from the given sigmas: sigma_ref / sigma_k
// with sigma_ref the smallest position sigma, so that the weighted
// position residuals stay lengths. Pose data need both sigmas or neither.
// Throws CommandError.
void apply_sigmas(const SigmaArguments& args, Measurement observed, Observations& obs);

}  // namespace kinsynth::cli
