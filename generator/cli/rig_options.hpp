// Command-line options that describe the measuring rig and the synthesis
// method, shared by analyze, synthesize and generate so that they read and
// check them alike.
#pragma once

#include <cstdint>
#include <string>

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/measurement.hpp"
#include "synthesis/synthesize.hpp"

namespace CLI {
class App;
}

namespace kinsynth::cli {

struct RigArguments {
  std::string measure = "pose";
  std::string tool_point;
  int samples = 0;
  std::uint64_t seed = 1;
};

// --measure (with `measures` listing the accepted names in its help),
// --tool-point, --samples, --seed.
void add_rig_options(CLI::App& cmd, RigArguments& args, const std::string& measures);
// Throws CommandError for an unknown measurement or a bad tool point.
MeasurementSpec measurement_spec(const RigArguments& args);
SamplingOptions sampling_options(const RigArguments& args);

struct SynthesisArguments {
  std::string method;  // empty: rules, or columns when a strategy is given
  std::string strategy;
};

// --method, --strategy.
void add_synthesis_options(CLI::App& cmd, SynthesisArguments& args);
// Throws CommandError for an unknown method, or a strategy with the rules.
SynthesisOptions synthesis_options(const SynthesisArguments& args, const RigArguments& rig);

}  // namespace kinsynth::cli
