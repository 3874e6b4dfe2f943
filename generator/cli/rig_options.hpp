// Command-line options that describe the measuring rig and the synthesis
// method, shared by analyze, synthesize, plan and generate so that they
// read and check them alike.
#pragma once

#include <cstdint>
#include <string>

#include "analysis/aggregated_jacobian.hpp"
#include "cli/command_builder.hpp"
#include "analysis/measurement.hpp"
#include "synthesis/synthesize.hpp"

namespace kinsynth::cli {

struct RigArguments {
  std::string measure = "pose";
  std::string tool_point{};
  int samples = 0;
  std::uint64_t seed = 1;
};

// Binds --measure, --tool-point, --samples, --seed.
void bind_rig_options(CommandBuilder& command, RigArguments& args);
// The rig measuring `model`. Throws CommandError for an unknown
// measurement or a bad tool point, and for a position-only rig that names
// no measured point when the model has no tool point: the end frame's
// origin would be measured silently, and that choice decides what is
// identifiable (it sets s), so it has to be made explicitly.
MeasurementSpec measurement_spec(const RigArguments& args, const Model& model);
SamplingOptions sampling_options(const RigArguments& args);

struct SynthesisArguments {
  std::string method;  // empty: rules, or columns when a strategy is given
  std::string strategy;
};

// Binds --method, --strategy.
void bind_synthesis_options(CommandBuilder& command, SynthesisArguments& args);
// Throws CommandError for an unknown method, or a strategy with the rules.
SynthesisOptions synthesis_options(const SynthesisArguments& args, const RigArguments& rig);

}  // namespace kinsynth::cli
